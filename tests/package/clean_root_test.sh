#!/usr/bin/env bash
# The Debian packages installed into a clean Debian 12 root (debootstrap --variant=minbase into a
# folder, Debian's mirror, no Docker): `apt-get install ./uavsim_*.deb ./uavsim-dev_*.deb` must
# pull in everything they need, then `uavsim --version`, a shipped scenario flown from
# /usr/share/uavsim, a world made by `uavsim import-osm` (its module from /usr/lib/uavsim),
# `import uavsim`, and tests/consumer built against the installed package
# (find_package and #include <uavsim/...>, and pkg-config) must work there.
#
# It downloads a Debian base system and the packages' dependencies (a few hundred MB) and takes
# minutes, so it runs only when asked: UAVSIM_CLEAN_ROOT_TEST=1 ctest -L package-root (exit 77,
# skipped, otherwise; and when not root or without debootstrap). UAVSIM_DEBIAN_MIRROR overrides
# http://deb.debian.org/debian. Usage: clean_root_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build_dir=$1
source_dir=$2
if [[ ${UAVSIM_CLEAN_ROOT_TEST:-0} != 1 ]]; then
  echo "clean root: skipped (UAVSIM_CLEAN_ROOT_TEST=1 runs it)"
  exit 77
fi
if [[ $(id -u) != 0 ]] || ! command -v debootstrap > /dev/null; then
  echo "clean root: skipped (needs root and debootstrap: apt-get install debootstrap)"
  exit 77
fi
mirror=${UAVSIM_DEBIAN_MIRROR:-http://deb.debian.org/debian}
work=$(mktemp -d /var/tmp/uavsim_clean_root.XXXXXX)
root=$work/root
mounted=()
cleanup() {
  for m in "${mounted[@]}"; do umount -l "$m" 2> /dev/null || true; done
  # Never delete through a mount that is still there (it would reach the host's /dev).
  if grep -q " $root/" /proc/mounts; then
    echo "clean root: $root still has mounts; left in place" >&2
    return
  fi
  rm -rf --one-file-system "$work"
}
trap cleanup EXIT
step() { echo "clean root: $* (at ${SECONDS} s)"; }
in_root() { chroot "$root" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root \
  DEBIAN_FRONTEND=noninteractive LC_ALL=C.UTF-8 "$@"; }

SECONDS=0
step "packaging"
cpack -G DEB --config "$build_dir/CPackConfig.cmake" -B "$work/debs" > "$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log"; exit 1; }

step "debootstrap bookworm (minbase) from $mirror"
debootstrap --variant=minbase bookworm "$root" "$mirror" > "$work/debootstrap.log" 2>&1 ||
  { tail -30 "$work/debootstrap.log"; exit 1; }
security=${mirror%/debian}/debian-security
cat > "$root/etc/apt/sources.list" <<SOURCES
deb $mirror bookworm main
deb $mirror bookworm-updates main
deb $security bookworm-security main
SOURCES
cp /etc/resolv.conf "$root/etc/resolv.conf" 2> /dev/null || true
for fs in proc sys dev; do
  if mount --bind "/$fs" "$root/$fs" 2> /dev/null; then mounted+=("$root/$fs"); fi
done

step "apt-get install ./uavsim_*.deb ./uavsim-dev_*.deb"
mkdir -p "$root/tmp/debs"
cp "$work"/debs/uavsim_*.deb "$work"/debs/uavsim-dev_*.deb "$root/tmp/debs/"
in_root apt-get update > "$work/apt.log" 2>&1
in_root sh -c 'apt-get install -y --no-install-recommends /tmp/debs/uavsim_*.deb /tmp/debs/uavsim-dev_*.deb' \
  >> "$work/apt.log" 2>&1 || { tail -40 "$work/apt.log"; exit 1; }

step "uavsim --version, a scenario, import-osm, import uavsim"
in_root uavsim --version
in_root uavsim run /usr/share/uavsim/scenarios/hover.yaml --out /tmp/hover --quiet
grep -q '"success": true' "$root/tmp/hover/summary.json" || { cat "$root/tmp/hover/summary.json"; exit 1; }
# import-osm loads its module (and the geodata libraries) from /usr/lib/uavsim.
cat > "$root/tmp/tree.osm" <<'OSM'
<?xml version='1.0' encoding='UTF-8'?>
<osm version="0.6"><node id="1" lat="47.1" lon="9.5"><tag k="natural" v="tree"/></node></osm>
OSM
in_root uavsim import-osm /tmp/tree.osm --bbox 47.0,9.4,47.2,9.6 --out /tmp/tree/tree.yaml --quiet
in_root uavsim validate /tmp/tree/tree.yaml
in_root python3 -c 'import uavsim; s = uavsim.load_scenario("/usr/share/uavsim/scenarios/hover.yaml"); print("import uavsim:", uavsim.__version__, s.name)'

step "the consumer project against the installed package"
in_root apt-get install -y --no-install-recommends cmake make g++ >> "$work/apt.log" 2>&1 ||
  { tail -40 "$work/apt.log"; exit 1; }
cp -r "$source_dir/tests/consumer" "$root/tmp/consumer"
in_root cmake -S /tmp/consumer -B /tmp/consumer/build -DCMAKE_BUILD_TYPE=Release > "$work/consumer.log"
in_root cmake --build /tmp/consumer/build >> "$work/consumer.log" 2>&1 || { tail -40 "$work/consumer.log"; exit 1; }
in_root /tmp/consumer/build/consumer
in_root /tmp/consumer/build/consumer_planning
in_root /tmp/consumer/build/consumer_control
in_root sh -c 'c++ -O2 /tmp/consumer/consumer_planning.cc -o /tmp/pc_planning $(pkg-config --cflags --libs uavsim-planning) && /tmp/pc_planning'
step "done: installed and used on a clean Debian 12"
