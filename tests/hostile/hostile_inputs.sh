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
# A* allocates per reached cell (2^27 cells); jump point search's bricks are built where the
# search goes, so its grid is bounded only by its 32-bit indices.
expect 2 "${located}scenario.planner.resolution: .*4.5e8 cells \(about 9.9 GB of address space" -- \
  "$uavsim" validate fine.yaml --set planner.search=astar
expect 2 "scenario.planner.resolution: .*5.6e10 cells; at most 2\^31 - 1" -- \
  "$uavsim" validate fine.yaml --set planner.resolution=0.02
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

# 11. Output paths that would replace an input, a device, a FIFO or another output (issue 41).
world lidarw.yaml "  objects:" "    - {name: box, box: {size: [2, 2, 4]}, position: [50, 60, 2]}"
scenario lidar.yaml lidarw.yaml "  planner: {type: straight}" "  sim: {max_time: 5}" \
  "  disturbances:" "    sensors:" \
  "      range: {type: lidar, horizontal_beams: 8, vertical_beams: 2, rate_hz: 5}"
sed -i 's/goal: \[90, 80, 10\]/goal: [12, 22, 10]/' lidar.yaml
cp lidar.yaml lidar_before.yaml
cp lidarw.yaml lidarw_before.yaml
expect 2 "^--save-map lidar.yaml: error: is the input file lidar.yaml" -- \
  "$uavsim" run lidar.yaml --save-map lidar.yaml --out map_run
if ! cmp -s lidar.yaml lidar_before.yaml; then
  echo "FAIL: --save-map overwrote the scenario file"
  failures=$((failures + 1))
  cp lidar_before.yaml lidar.yaml
fi
expect 2 "^--save-map lidarw.yaml: error: is the input file" -- \
  "$uavsim" run lidar.yaml --save-map lidarw.yaml --out map_run
cp lidarw_before.yaml lidarw.yaml
mkfifo map.fifo
expect 2 "^--save-map map.fifo: error: is a FIFO" -- "$uavsim" run lidar.yaml --save-map map.fifo
ln -s /dev/null null.bt
expect 2 "^--save-map null.bt: error: is a symbolic link to a character device" -- \
  "$uavsim" run lidar.yaml --save-map null.bt
expect 2 "^--save-map map_run/summary.json: error: is where this command also writes" -- \
  "$uavsim" run lidar.yaml --save-map map_run/summary.json --out map_run
expect 2 "^--save-map map_run: error: is where this command also writes" -- \
  "$uavsim" run lidar.yaml --save-map map_run --out map_run
expect 2 "^--save-map /proc: error: cannot write into this folder" -- \
  "$uavsim" run lidar.yaml --save-map /proc/map.bt --out map_run
expect 2 "^--out /proc/run: error: cannot create this folder" -- \
  "$uavsim" run lidar.yaml --out /proc/run
mkdir fifo_out && mkfifo fifo_out/summary.json
expect 2 "^--out fifo_out: error: fifo_out/summary.json is a FIFO" -- \
  "$uavsim" run lidar.yaml --out fifo_out
mkdir linked_out && ln lidar.yaml linked_out/report.html
expect 2 "^--out linked_out: error: linked_out/report.html is the input file lidar.yaml" -- \
  "$uavsim" run lidar.yaml --out linked_out
expect 0 "^wrote map.bt" -- "$uavsim" run lidar.yaml --save-map map.bt --out map_run -q
# Other commands: a file or a batch folder as --out is refused before any work.
expect 2 "^--out a_file: error: names an existing file" -- "$uavsim" compare batch_dir batch_dir --out a_file
expect 2 "^--out batch_dir: error: holds a batch" -- "$uavsim" compare batch_dir batch_dir --out batch_dir
expect 2 "^--out batch_dir: error: holds a batch" -- "$uavsim" plan ok.yaml --out batch_dir
expect 2 "^--out batch_dir: error: holds a batch" -- \
  "$uavsim" bench-planner --scenario ok.yaml --planners astar --out batch_dir
printf 'voxel 4 4 4\n' >tiny.3dmap
printf 'version 1\ntiny.3dmap\n0 0 0 3 3 3 5.19615 1\n' >tiny.3dscen
expect 2 "^--out a_file: error: names an existing file" -- \
  "$uavsim" bench-planner --map tiny.3dmap --scen tiny.3dscen --out a_file
expect 2 "^--out map_run: error: holds the output of one run" -- \
  "$uavsim" bench-planner --map tiny.3dmap --scen tiny.3dscen --out map_run

# 12. Nothing on stderr under --quiet: OctoMap printed " done." for every map it wrote, and a
# batch serialised the map of every run it never writes.
sed 's/  sim: {max_time: 5}/  sim: {max_time: 5, save_map: true}\n  monte_carlo: {runs: 2}/' \
  lidar.yaml >lidar_batch.yaml
quiet_case() {  # quiet_case COMMAND...: exit 0 and nothing on stderr
  cases=$((cases + 1))
  if ! (timeout 20 "$@" >/dev/null 2>quiet.err) || [[ -s quiet.err ]]; then
    echo "FAIL (stderr not empty or exit not 0): $*"
    head -c 300 quiet.err
    failures=$((failures + 1))
  fi
}
quiet_case "$uavsim" run lidar_batch.yaml --out quiet_run -q
quiet_case "$uavsim" batch lidar_batch.yaml --out quiet_batch --jobs 1 -q

# 15. runs.csv and manifest.json read back (compare, resume): bounded, every row accounted for.
edited() {  # edited NAME SED-SCRIPT: a copy of batch_dir with its runs.csv edited
  rm -rf "$1"
  cp -r batch_dir "$1"
  sed -i "$2" "$1/runs.csv"
}
edited junk_row '2a this,is,not,a,row'
expect 2 "junk_row/runs.csv:3:1: error: not a row of this batch" -- "$uavsim" compare batch_dir junk_row
expect 2 "junk_row/runs.csv:3:1: error: not a row" -- "$uavsim" batch b.yaml --out junk_row -q
edited dup_row '2p'
expect 2 "dup_row/runs.csv:3:1: error: run [0-9]+ again \(first at line 2\)" -- \
  "$uavsim" compare batch_dir dup_row
edited bad_success '2s/^\([0-9]*,[0-9]*\),[a-z]*,[a-z_]*,/\1,true,collision,/'
expect 2 "bad_success/runs.csv:2:1: error: success is true with failure 'collision'" -- \
  "$uavsim" compare batch_dir bad_success
# The largest doubles are finite, but no flight's: the plots' scales overflowed (exit 1).
edited huge_value '2s/^\([0-9]*,[0-9]*,[a-z]*,[a-z_]*\),[^,]*,/\1,1.7976931348623157e+308,/'
expect 2 "huge_value/runs.csv:2:1: error: .* is 1.7976931348623157e\+308, beyond what a flight" -- \
  "$uavsim" compare batch_dir huge_value
rm -rf big_csv && cp -r batch_dir big_csv && truncate -s 2200M big_csv/runs.csv
expect 2 "big_csv/runs.csv: error: is 2306867200 bytes, more than the 2 runs of manifest.json can fill" -- \
  "$uavsim" compare batch_dir big_csv
rm -rf big_csv
rm -rf bad_sets && cp -r batch_dir bad_sets
sed -i 's/"sets": \[\]/"sets": ["no_equals_sign"]/' bad_sets/manifest.json
expect 2 "bad_sets/manifest.json: error: sets.0: --set no_equals_sign: error: expected KEY=VALUE" -- \
  "$uavsim" compare batch_dir bad_sets

# 13. bench-planner: each mode's options, planner lists, counts in decimal (issue 41).
expect 2 "^uavsim bench-planner: error: --map is read only without --scenario" -- \
  "$uavsim" bench-planner --scenario ok.yaml --planners astar --map tiny.3dmap --out bp
expect 2 "^uavsim bench-planner: error: --limit is read only without --scenario" -- \
  "$uavsim" bench-planner --scenario ok.yaml --planners astar --limit 3 --out bp
expect 2 "^uavsim bench-planner: error: --planners is read only with --scenario" -- \
  "$uavsim" bench-planner --map tiny.3dmap --scen tiny.3dscen --planners astar --out bp
expect 2 "names 'astar' twice" -- "$uavsim" bench-planner --scenario ok.yaml --planners astar,astar
expect 2 "has an empty name" -- "$uavsim" bench-planner --scenario ok.yaml --planners astar,,rrt_star
expect 2 "has an empty name" -- "$uavsim" bench-planner --scenario ok.yaml --planners astar,
expect 2 "--bootstrap: expected a decimal integer, got '0x10'" -- \
  "$uavsim" compare batch_dir batch_dir --bootstrap 0x10
expect 0 "compared" -- "$uavsim" compare batch_dir batch_dir --bootstrap 010 --out cmp_010
if ! grep -q '"resamples": 10,' cmp_010/compare.json; then
  echo "FAIL: --bootstrap 010 was not 10 resamples: $(grep resamples cmp_010/compare.json)"
  failures=$((failures + 1))
fi

# 14. The Slurm scripts: refused before anything is queued or written (issue 41).
slurm=$src/tools/slurm
mkdir -p noslurm_bin
for tool in bash dirname realpath cat mkdir awk sort paste; do
  ln -sf "$(command -v "$tool")" noslurm_bin/
done
expect 2 "no 'sbatch' on PATH: run this on a Slurm login node" -- \
  env PATH="$work/noslurm_bin" UAVSIM="$uavsim" bash "$slurm/submit.sh" ok.yaml slurm_out 2
if [[ -e slurm_out ]]; then
  echo "FAIL: submit.sh without sbatch wrote into OUT"
  failures=$((failures + 1))
fi
expect 2 "--runs must be a positive whole number, got 'abc'" -- \
  bash "$slurm/submit.sh" ok.yaml slurm_out 2 --runs abc
expect 2 "--seed must be a whole number in \[0, 2\^64 - 1\], got '-5'" -- \
  bash "$slurm/submit.sh" ok.yaml slurm_out 2 --seed -5
expect 2 "got '18446744073709551616'" -- \
  bash "$slurm/submit.sh" ok.yaml slurm_out 2 --seed 18446744073709551616
expect 2 "SHARDS must be at most 4000000" -- \
  bash "$slurm/submit.sh" ok.yaml slurm_out 7766279631452241919
expect 2 "SHARDS \(5\) is more than --runs \(3\)" -- \
  bash "$slurm/submit.sh" ok.yaml slurm_out 5 --runs 3
# resume.sh OUT 0 0: shard 0 submitted once (a stand-in sbatch records what it was given).
mkdir -p fakeslurm_bin slurm_resume/slurm
printf '#!/bin/bash\necho "$*" >>%q/sbatch.log\necho 4242\n' "$work" >fakeslurm_bin/sbatch
printf '#!/bin/bash\n' >fakeslurm_bin/squeue
chmod +x fakeslurm_bin/sbatch fakeslurm_bin/squeue
printf 'declare -- UAVSIM=%q\ndeclare -- SCENARIO=%q\ndeclare -- SHARDS="4"\ndeclare -a BATCH_ARGS=()\n' \
  "$uavsim" "$work/ok.yaml" >slurm_resume/slurm/submit.env
printf 'declare -a slurm_opts=()\ndeclare -a extra_opts=()\ndeclare -- cpus="1"\n' \
  >slurm_resume/slurm/sbatch.env
expect 0 "shards: job 4242 \(array 0,2\)" -- \
  env PATH="$work/fakeslurm_bin:$PATH" bash "$slurm/resume.sh" slurm_resume 0 00 2 0
if ! grep -q -- "--array=0,2 " sbatch.log; then
  echo "FAIL: resume.sh OUT 0 00 2 0 did not submit shards 0 and 2 once each: $(cat sbatch.log)"
  failures=$((failures + 1))
fi

# 16. Valid but slow: a long flight says how far it is (after 5 s, then every 10 s) and Ctrl-C
# stops it (issue 41: an MPC horizon of 100 or a 1000 Hz range sensor ran for many minutes).
scenario slow.yaml plain.yaml "  planner: {type: straight}" "  success: {settle_time: 3500}" \
  "  vehicle: {battery: none}" "  sim: {max_time: 3600, physics_hz: 20000, control_hz: 1000}"
sed -i 's/goal: \[90, 80, 10\]/goal: [10, 20, 10]/' slow.yaml
cases=$((cases + 1))
timeout -s INT 9 "$uavsim" run slow.yaml --out slow_run >slow.out 2>&1
rc=$?
if [[ $rc != 124 ]] || ! grep -Eq "^uavsim: [0-9.]+ s of at most 3600.0 s flown in [0-9]+ s of wall time" slow.out; then
  echo "FAIL ($rc): a slow flight showed no progress in 9 s"
  head -c 600 slow.out
  failures=$((failures + 1))
fi

echo "$cases cases, $failures failed"
((failures == 0))
