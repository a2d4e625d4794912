#!/usr/bin/env bash
# Hostile inputs (one case per class of the defects they stand for): each must end with
# exit 2 and a located message (FILE:LINE:COL or the flag) within a few seconds and under
# `ulimit -v 3000000`, or, where the input is valid but heavy, run to the end.
# Usage: hostile_inputs.sh UAVSIM SOURCE_DIR
set -uo pipefail
uavsim=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
failures=0
cases=0

# expect CODE PATTERN -- COMMAND...: the exit code, and PATTERN (grep -E) in stderr+stdout.
expect() {
  local code=$1 pattern=$2
  shift 3
  cases=$((cases + 1))
  local start=$SECONDS
  (ulimit -v 3000000; timeout 20 "$@") >out.txt 2>&1
  local rc=$?
  local took=$((SECONDS - start))
  if [[ $rc != "$code" ]] || ! grep -Eq -- "$pattern" out.txt || ((took > 10)); then
    echo "FAIL ($rc in ${took}s, wanted $code and /$pattern/): $*"
    head -c 600 out.txt
    echo
    failures=$((failures + 1))
  fi
}

world() {  # world NAME LINES...: a corridor world with extra lines appended
  local name=$1
  shift
  {
    echo "world:"
    echo "  name: w"
    echo "  bounds: {min: [0, 0, 0], max: [100, 100, 45]}"
    echo "  ground: {height: 0.0}"
    printf '%s\n' "$@"
  } >"$name"
}
scenario() {  # scenario NAME WORLD LINES...
  local name=$1 w=$2
  shift 2
  {
    echo "scenario:"
    echo "  name: s"
    echo "  world: $w"
    echo "  mission: {type: goto, start: [10, 20, 10], goal: [90, 80, 10]}"
    printf '%s\n' "$@"
  } >"$name"
}
located='^[^ ]+:[0-9]+:[0-9]+: error: '

# 1. Geometry whose discretisation grows with its size.
world far.yaml "  power_lines:" "    - {name: l, from: [25, 50, 1e7], to: [75, 50, 10]}"
expect 2 "${located}world.power_lines.0.from: .*beyond the world bounds" -- "$uavsim" validate far.yaml
world sag.yaml "  power_lines:" "    - {name: l, from: [25, 50, 10], to: [75, 50, 10], sag: 1e6}"
expect 2 "${located}world.power_lines.0.sag: " -- "$uavsim" validate sag.yaml
world long.yaml "  power_lines:" "    - {name: l, from: [-40, 50, 10], to: [1e5, 50, 10]}"
expect 2 "${located}world.power_lines.0.to: " -- "$uavsim" validate long.yaml
world scaled.yaml "  objects:" \
  "    - {name: t, mesh: $src/meshes/tree.obj, position: [50, 50, 0], scale: 1e300}"
expect 2 "${located}world.objects.0.position: .*from \[" -- "$uavsim" validate scaled.yaml
world farbox.yaml "  objects:" "    - {name: b, box: {size: [1, 1, 1]}, position: [1e9, 0, 0]}"
expect 2 "${located}world.objects.0.position: " -- "$uavsim" validate farbox.yaml

# 2. Voxel files too large.
python3 -c "
import random
random.seed(1)
print('voxel 300 300 300')
for i in range(250000): print(random.randrange(300), random.randrange(300), random.randrange(300))
" >big.vox
world vox.yaml "  objects:" "    - {name: v, voxels: {file: big.vox}, position: [0, 0, 0]}"
expect 2 "${located}world.objects.0.voxels.file: big.vox:[0-9]+: error: more than 200000" -- \
  "$uavsim" validate vox.yaml
python3 -c "
print('voxel 100 100 10')
for i in range(0, 100, 2):
  for j in range(0, 100, 2): print(i, j, 0)
" >sparse.vox
sed 's/big.vox/sparse.vox/' vox.yaml >sparse.yaml
expect 0 "ok" -- "$uavsim" validate sparse.yaml
printf 'voxel 1 1 1\n' >empty.vox
sed 's/big.vox/empty.vox/' vox.yaml >emptyvox.yaml
expect 2 "${located}.*no occupied cells" -- "$uavsim" validate emptyvox.yaml
printf 'voxel 2000000000 2000000000 2000000000\n0 0 0\n' >huge.vox
sed 's/big.vox/huge.vox/' vox.yaml >hugevox.yaml
expect 2 "${located}.*at most 2\^40" -- "$uavsim" validate hugevox.yaml

# 3. Start inside a closed mesh (the building is closed; its clearance is to its walls).
world house.yaml "  objects:" \
  "    - {name: house, class: building, mesh: $src/meshes/building.obj, position: [50, 50, 0], scale: 3}"
scenario inside.yaml house.yaml "  planner: {safety_radius: 0.2}"
sed -i 's/start: \[10, 20, 10\]/start: [50, 50, 6]/' inside.yaml
expect 2 "${located}scenario.mission.start: .*inside building 'house'" -- "$uavsim" validate inside.yaml

# 4. Grids too fine for memory, at the key, with the estimate.
world plain.yaml
scenario fine.yaml plain.yaml "  planner: {resolution: 0.1}"
expect 2 "${located}scenario.planner.resolution: .*4.5e8 cells \(about 9.9 GB of address space" -- \
  "$uavsim" validate fine.yaml
scenario ok.yaml plain.yaml
expect 2 "^--set planner.resolution=0.05: error: scenario.planner.resolution: " -- \
  "$uavsim" run ok.yaml --set planner.resolution=0.05 --out run_fine
expect 2 "ant walks" -- "$uavsim" validate ok.yaml --set planner.type=aco \
  --set planner.apf_aco.ants=100000 --set planner.apf_aco.iterations=1000

# 5. User mistakes that were internal errors.
printf 'scenario:\n  name: "\xff\xfe"\n  world: plain.yaml\n  mission: {type: goto, start: [10, 20, 10], goal: [90, 80, 10]}\n' >utf.yaml
expect 2 "${located}scenario.name: expected text in UTF-8" -- "$uavsim" run utf.yaml
scenario longname.yaml plain.yaml
sed -i "s/name: s/name: $(printf 'n%.0s' {1..300})/" longname.yaml
expect 2 "${located}scenario.name: expected a name of at most 128 bytes" -- "$uavsim" run longname.yaml
scenario longpath.yaml "$(printf 'd%.0s' {1..5000}).yaml"
expect 2 "${located}scenario.world: expected at most 4096 bytes" -- "$uavsim" validate longpath.yaml
touch a_file
expect 2 "^--out a_file: error: names an existing file" -- "$uavsim" run ok.yaml --out a_file

# 6. Silently accepted.
printf 'scenario:\n  name: a\nscenario:\n  name: b\n' >dup.yaml
expect 2 "${located}scenario: duplicate top-level key" -- "$uavsim" validate dup.yaml
cp ok.yaml two.yaml
printf -- '---\nscenario: {}\n' >>two.yaml
expect 2 "${located}a second YAML document" -- "$uavsim" validate two.yaml
expect 2 "^--seed -1: error: " -- "$uavsim" run ok.yaml --seed -1
expect 2 "^--seed 18446744073709551616: error: " -- "$uavsim" run ok.yaml --seed 18446744073709551616
expect 2 "^--seed -1: error: " -- "$uavsim" batch ok.yaml --seed -1 --runs 1
expect 2 "^--set sim.max_time.=1.5: error: the key has an empty component" -- \
  "$uavsim" validate ok.yaml --set sim.max_time.=1.5
expect 2 "^--out: error: expected a folder, got an empty string" -- "$uavsim" run ok.yaml --out ""

# 7. FIFOs and devices.
mkfifo fifo.vox
sed 's/big.vox/fifo.vox/' vox.yaml >fifovox.yaml
expect 2 "${located}.*fifo.vox: error: not a regular file" -- "$uavsim" validate fifovox.yaml
mkfifo fifo.yaml
expect 2 "fifo.yaml: error: not a regular file" -- "$uavsim" validate fifo.yaml
printf 'version 1\n' >p.3dscen
expect 2 "^/dev/zero: error: --map: not a regular file" -- \
  "$uavsim" bench-planner --map /dev/zero --scen p.3dscen
mkfifo fifo.3dmap
expect 2 "fifo.3dmap: error: --map: not a regular file" -- \
  "$uavsim" bench-planner --map fifo.3dmap --scen p.3dscen
printf 'voxel 4000 4000 4000\n' >huge.3dmap
expect 2 "^huge.3dmap:1:1: error: --map: the map's grid of 6.4e10 cells" -- \
  "$uavsim" bench-planner --map huge.3dmap --scen p.3dscen
world fifomesh.yaml "  objects:" "    - {name: m, mesh: fifo.yaml, position: [50, 50, 0]}"
expect 2 "${located}.*is not a regular file" -- "$uavsim" validate fifomesh.yaml

# A document beginning with ',' made yaml-cpp 0.7 loop, allocating (found by the fuzzer).
printf '# a comment\n, ground: {height: 0.0}\n' >comma.yaml
expect 2 "^comma.yaml:2:1: error: invalid YAML: a line cannot begin with ','" -- \
  "$uavsim" validate comma.yaml
expect 2 "${located}invalid YAML: a line cannot begin with ','" -- \
  "$uavsim" validate "$src/tests/fuzz/regressions/world/leading_comma_hang.yaml"
expect 2 "${located}invalid YAML: a line cannot begin with ','" -- \
  "$uavsim" validate "$src/tests/fuzz/regressions/scenario/indented_comma_hang.yaml"
expect 2 "${located}invalid YAML: a line cannot begin with ','" -- \
  "$uavsim" validate "$src/tests/fuzz/regressions/scenario/comma_after_apostrophe_hang.yaml"

# 8. Empty mappings are located.
printf 'scenario:\n' >empty.yaml
expect 2 "^empty.yaml:2:1: error: scenario: missing required key 'name'" -- "$uavsim" validate empty.yaml
printf 'world:\n  name: w\n  bounds:\n' >emptybounds.yaml
expect 2 "${located}world.bounds: missing required key 'min'" -- "$uavsim" validate emptybounds.yaml
scenario emptymission.yaml plain.yaml
sed -i 's/  mission: .*/  mission:/' emptymission.yaml
expect 2 "${located}scenario.mission: missing required key 'type'" -- "$uavsim" validate emptymission.yaml

# 9. Output folders.
scenario b.yaml plain.yaml "  planner: {type: straight}" "  sim: {max_time: 5}" "  monte_carlo: {runs: 2}"
expect 0 "wrote" -- "$uavsim" batch b.yaml --out batch_dir --jobs 1 -q
expect 2 "^--out batch_dir: error: holds a batch" -- "$uavsim" run b.yaml --out batch_dir
expect 0 "wrote" -- "$uavsim" batch b.yaml --out s0 --shard 0/2 --jobs 1 -q
expect 0 "wrote" -- "$uavsim" batch b.yaml --out s1 --shard 1/2 --jobs 1 -q
expect 2 "^--out s0: error: holds a shard" -- "$uavsim" merge s0 s1 --out s0
touch batch_dir/.runs.csv.tmp.99999
expect 0 "wrote" -- "$uavsim" batch b.yaml --out batch_dir --jobs 1 -q
if [[ -e batch_dir/.runs.csv.tmp.99999 ]]; then
  echo "FAIL: a stale temporary file survived a resume"
  failures=$((failures + 1))
fi
# A batch holding the lock: a second one on the same folder is refused.
(flock -x 9; sleep 3) 9>batch_dir/.lock &
sleep 0.5
expect 2 "another uavsim batch is writing this folder" -- "$uavsim" batch b.yaml --out batch_dir -q
wait

# A tune into a batch's folder, and one whose runs and budget reach beyond their bounds.
tune=(tune b.yaml --param trajectory.max_speed=1:4 --objective metrics.tracking.rmse_m.mean)
expect 2 "^--out batch_dir: error: holds a batch" -- "$uavsim" "${tune[@]}" --runs 2 --budget 2 --out batch_dir
expect 2 "^--budget 1000000: error: expected a number of candidates in \[1, 100000\]" -- \
  "$uavsim" "${tune[@]}" --runs 2 --budget 1000000 --out tune_dir
expect 2 "^--runs 100000000: error: expected the runs of each candidate" -- \
  "$uavsim" "${tune[@]}" --runs 100000000 --budget 2 --out tune_dir

# 10. Mesh formats the contract does not name: assimp's other importers, in a child process.
python3 -c "n = 2000000; open('deep.x', 'w').write('xof 0303txt 0032\\n' + 'Frame{' * n + '}' * n)"
world deepx.yaml "  objects:" "    - {name: m, mesh: deep.x, position: [50, 50, 0]}"
expect 2 "${located}world.objects.0.mesh: .*assimp's import was killed by signal 11" -- \
  "$uavsim" validate deepx.yaml
printf 'OFF\n1000000000 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >huge.off
world hugeoff.yaml "  objects:" "    - {name: m, mesh: huge.off, position: [50, 50, 0]}"
expect 2 "${located}world.objects.0.mesh: .*its import ran out of memory" -- \
  "$uavsim" validate hugeoff.yaml

echo "$cases cases, $failures failed"
((failures == 0))
