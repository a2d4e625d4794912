#!/usr/bin/env bash
# Installs the build into a temporary prefix and builds tests/consumer against it twice: with
# find_package(uavsim CONFIG) from the prefix, and with add_subdirectory() of the source tree;
# runs both consumers. Usage: consumer_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
source_dir=$1
build_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)

cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
test -x "$work/prefix/bin/uavsim"
test -f "$work/prefix/include/uavsim/planning/astar.h"
test -f "$work/prefix/lib/pkgconfig/uavsim.pc"
"$work/prefix/bin/uavsim" --version

cmake -S "$source_dir/tests/consumer" -B "$work/installed" "${generator[@]}" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log"
cmake --build "$work/installed" > "$work/build.log"
"$work/installed/consumer"

# pkg-config: the Eigen-only libraries compile and link from the .pc file alone.
PKG_CONFIG_PATH="$work/prefix/lib/pkgconfig" pkg-config --exists uavsim
# shellcheck disable=SC2046
c++ -O2 "$source_dir/tests/consumer/consumer_planning.cc" -o "$work/pc" \
  $(PKG_CONFIG_PATH="$work/prefix/lib/pkgconfig" pkg-config --cflags --libs uavsim)
"$work/pc"

# add_subdirectory() of the source tree: the planning library only (the whole simulator
# would be built again from source), unoptimised: this checks that the tree builds as a
# subdirectory, and its sources at -O3 were most of this test's time.
cmake -S "$source_dir/tests/consumer" -B "$work/subdir" "${generator[@]}" \
  -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O0 -DUAVSIM_SOURCE="$source_dir" \
  > "$work/configure2.log"
cmake --build "$work/subdir" --target consumer_planning --parallel "$(nproc)" > "$work/build2.log"
"$work/subdir/consumer_planning"
echo "consumer: installed, find_package, pkg-config and add_subdirectory all work"
