#!/usr/bin/env bash
# The Debian packages of cmake/package.cmake, built from the build folder with `cpack -G DEB`:
# each holds what it should (the program, the Python module and the shipped data in uavsim; the
# libraries, <uavsim/...> headers, CMake package and pkg-config files in uavsim-dev), nothing
# twice, no absolute path in the CMake package, and declares its dependencies: every shared
# library the program and the module load belongs to a package in uavsim's Depends, and
# uavsim-dev depends on uavsim and on the -dev packages an importer's find_package needs.
# The install into a clean Debian 12 root is tests/package/clean_root_test.sh.
# Usage: deb_contents_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build_dir=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "package: $*" >&2; exit 1; }

SECONDS=0
cpack -G DEB --config "$build_dir/CPackConfig.cmake" -B "$work" > "$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log"; fail "cpack failed"; }
shopt -s nullglob
runtime=("$work"/uavsim_*.deb)
dev=("$work"/uavsim-dev_*.deb)
((${#runtime[@]} == 1 && ${#dev[@]} == 1)) || fail "expected one uavsim_*.deb and one uavsim-dev_*.deb in: $(ls "$work")"
version=$(grep -oP 'project\(uavsim VERSION \K[0-9.]+' "$source_dir/CMakeLists.txt")
[[ $(dpkg-deb -f "${runtime[0]}" Version) == "$version" ]] || fail "uavsim's version is not $version"

dpkg-deb -c "${runtime[0]}" | awk '{print $6}' | sed 's|^\./|/|' > "$work/runtime.files"
dpkg-deb -c "${dev[0]}" | awk '{print $6}' | sed 's|^\./|/|' > "$work/dev.files"
expect() {  # FILE_LIST PATTERN...
  local list=$1; shift
  for pattern in "$@"; do
    grep -qE "^$pattern\$" "$list" || fail "$(basename "$list" .files) lacks $pattern"
  done
}
expect "$work/runtime.files" /usr/bin/uavsim /usr/lib/uavsim/import_osm.so \
  '/usr/lib/python3(\.[0-9]+)?/dist-packages/uavsim/_core\.cpython-[0-9]+-x86_64-linux-gnu\.so' \
  '/usr/lib/python3(\.[0-9]+)?/dist-packages/uavsim/(__init__|gym|_data)\.py' \
  /usr/share/uavsim/scenarios/gym_goto.yaml /usr/share/uavsim/worlds/landing_field.yaml \
  /usr/share/uavsim/scenarios/hover.yaml /usr/share/uavsim/worlds/open_field.yaml \
  /usr/share/uavsim/meshes/tree.obj /usr/share/uavsim/docs/uavsim.schema.json \
  /usr/share/doc/uavsim/LICENSE /usr/share/doc/uavsim/THIRD_PARTY.md
expect "$work/dev.files" /usr/include/uavsim/planning/astar.h /usr/include/uavsim/sim/flight/flight.h \
  /usr/include/uavsim/control/cascade_controller.h /usr/lib/libuavsim_planning.a \
  /usr/lib/libuavsim_batch.a /usr/lib/cmake/uavsim/uavsimConfig.cmake \
  /usr/lib/cmake/uavsim/uavsimTargets.cmake /usr/lib/pkgconfig/uavsim-planning.pc \
  /usr/lib/pkgconfig/uavsim-control.pc
# Every header of the tree is in uavsim-dev.
for h in $(cd "$source_dir" && find control planning sim -name '*.h'); do
  grep -qx "/usr/include/uavsim/$h" "$work/dev.files" || fail "uavsim-dev lacks include/uavsim/$h"
done
overlap=$(comm -12 <(grep -v '/$' "$work/runtime.files" | sort) <(grep -v '/$' "$work/dev.files" | sort))
[[ -z $overlap ]] || fail "both packages hold $overlap"

# No absolute path in what an importer reads.
dpkg-deb -x "${dev[0]}" "$work/dev"
if grep -rlE '/usr/lib/x86_64-linux-gnu/|/usr/local|/work/|/tmp/' "$work/dev/usr/lib/cmake" \
    "$work/dev/usr/lib/pkgconfig"; then
  fail "the files above name an absolute path"
fi

# uavsim's Depends: the package of every shared library the program and the modules link.
depends=$(dpkg-deb -f "${runtime[0]}" Depends)
# The package names of Depends, one a line, versions dropped.
depends_names=$(echo "$depends" | tr ',|' '\n\n' | sed 's/(.*//; s/ //g' | sort -u)
dpkg-deb -x "${runtime[0]}" "$work/runtime"
module=$(find "$work/runtime/usr/lib" -name '_core.cpython-*.so')
for binary in "$work/runtime/usr/bin/uavsim" "$module" "$work/runtime/usr/lib/uavsim/import_osm.so"; do
  # Their direct dependencies (NEEDED); the libraries' own come with those libraries' packages.
  for soname in $(readelf -d "$binary" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p'); do
    [[ $soname == ld-linux* ]] && continue  # the dynamic loader, libc6's
    lib=$(ldd "$binary" | awk -v s="$soname" '$1 == s && $3 ~ /^\// {print $3}')
    [[ -n $lib ]] || fail "$(basename "$binary") needs $soname, which is not found"
    real=$(readlink -f "$lib")
    owner=$(dpkg -S "$lib" 2>/dev/null || dpkg -S "$real" 2>/dev/null || dpkg -S "${lib#/usr}" 2>/dev/null || true)
    owner=${owner%%:*}
    [[ -n $owner ]] || fail "no Debian package holds $lib (loaded by $(basename "$binary"))"
    grep -qxF "$owner" <<< "$depends_names" ||
      fail "$(basename "$binary") loads $lib of $owner, which uavsim does not depend on ($depends)"
  done
done
for p in python3-numpy 'python3 \(>= 3\.11\)'; do
  [[ $depends =~ $p ]] || fail "uavsim does not depend on $p ($depends)"
done
dev_depends=$(dpkg-deb -f "${dev[0]}" Depends)
for p in "uavsim (= $version)" libeigen3-dev libompl-dev libfcl-dev libbullet-dev libembree-dev \
    coinor-libclp-dev libassimp-dev libyaml-cpp-dev liboctomap-dev nlohmann-json3-dev libboost-dev \
    libutf8proc-dev zlib1g-dev; do
  [[ $dev_depends == *"$p"* ]] || fail "uavsim-dev does not depend on $p ($dev_depends)"
done
echo "package: $(basename "${runtime[0]}") ($(du -k "${runtime[0]}" | cut -f1) kB, depends: $depends)"
echo "package: $(basename "${dev[0]}") ($(du -k "${dev[0]}" | cut -f1) kB)"
echo "package: contents and dependencies as they should be (${SECONDS} s)"
