#!/usr/bin/env bash
# Installs the build into a temporary prefix, moves the prefix elsewhere (the package must be
# relocatable), and builds tests/consumer against it: with find_package(uavsim CONFIG), with
# pkg-config (uavsim-planning and uavsim-control, each linking only its own libraries), and with
# add_subdirectory() of the source tree; runs every consumer. Usage: consumer_test.sh SOURCE_DIR
# BUILD_DIR
set -euo pipefail
source_dir=$1
build_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)

cmake --install "$build_dir" --prefix "$work/installed_at" > "$work/install.log"
# Relocatable: nothing installed names the prefix it was installed to, or a system library's
# absolute path (OMPL's was once hard-coded); the prefix then moves.
if grep -rlE "$work/installed_at|/usr/lib/x86_64-linux-gnu/lib" "$work/installed_at/lib/cmake" \
    "$work/installed_at/lib/pkgconfig"; then
  echo "consumer: the files above name an absolute path" >&2
  exit 1
fi
mv "$work/installed_at" "$work/prefix"
test -x "$work/prefix/bin/uavsim"
test -f "$work/prefix/include/uavsim/planning/astar.h"
# The installed headers include each other as "uavsim/...", never by the generic folder names.
if grep -rlE '#include "(control|planning|sim)/' "$work/prefix/include/uavsim"; then
  echo "consumer: installed headers include the project's headers without uavsim/" >&2
  exit 1
fi
"$work/prefix/bin/uavsim" --version
# import-osm's module is found from the moved program (lib/uavsim/ beside bin/).
printf '%s\n' "<?xml version='1.0' encoding='UTF-8'?>" '<osm version="0.6">' \
  '<node id="1" lat="47.1" lon="9.5"><tag k="natural" v="tree"/></node></osm>' > "$work/tree.osm"
"$work/prefix/bin/uavsim" import-osm "$work/tree.osm" --bbox 47.0,9.4,47.2,9.6 \
  --out "$work/tree/tree.yaml" --quiet
"$work/prefix/bin/uavsim" validate "$work/tree/tree.yaml"

cmake -S "$source_dir/tests/consumer" -B "$work/installed" "${generator[@]}" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log"
cmake --build "$work/installed" > "$work/build.log"
"$work/installed/consumer"
"$work/installed/consumer_control"

# pkg-config: each Eigen-only library compiles and links from its .pc file alone, and a
# planning-only program links no QP solver.
export PKG_CONFIG_PATH="$work/prefix/lib/pkgconfig"
planning_flags=$(pkg-config --cflags --libs uavsim-planning)
if [[ $planning_flags == *Clp* || $planning_flags == *lapack* || $planning_flags == *blas* ]]; then
  echo "consumer: uavsim-planning.pc links $planning_flags" >&2
  exit 1
fi
# shellcheck disable=SC2086
c++ -O2 "$source_dir/tests/consumer/consumer_planning.cc" -o "$work/pc_planning" $planning_flags
"$work/pc_planning"
# shellcheck disable=SC2046
c++ -O2 "$source_dir/tests/consumer/consumer_control.cc" -o "$work/pc_control" \
  $(pkg-config --cflags --libs uavsim-control)
"$work/pc_control"
pkg-config --exists uavsim  # the deprecated one, both
unset PKG_CONFIG_PATH

# add_subdirectory() of the source tree: the planning library only (the whole simulator
# would be built again from source), unoptimised: this checks that the tree builds as a
# subdirectory, and its sources at -O3 were most of this test's time.
cmake -S "$source_dir/tests/consumer" -B "$work/subdir" "${generator[@]}" \
  -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O0 -DUAVSIM_SOURCE="$source_dir" \
  > "$work/configure2.log"
cmake --build "$work/subdir" --target consumer_planning --parallel "$(nproc)" > "$work/build2.log"
"$work/subdir/consumer_planning"
echo "consumer: installed and moved, find_package, pkg-config and add_subdirectory all work"
