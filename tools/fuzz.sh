#!/usr/bin/env bash
# Fuzzes the loaders with libFuzzer (clang 14, AddressSanitizer): builds the harnesses of
# tests/fuzz into build/fuzz, replays every saved crash (tests/fuzz/regressions/HARNESS/),
# then runs each harness for FUZZ_SECONDS (default 12) on a corpus seeded from
# tests/fuzz/corpus/HARNESS/ and the shipped scenarios, worlds and meshes. FUZZ_BUILD_DIR names
# a clang sanitizer build (-DUAVSIM_SANITIZE=ON) to take the harnesses from instead, as CI does.
# Exit 0 when nothing crashed; a crash is saved in the build's artifacts/ (copy it into
# tests/fuzz/regressions/HARNESS/ once fixed, so it is replayed for ever).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${FUZZ_BUILD_DIR:-$root/build/fuzz}
seconds=${FUZZ_SECONDS:-12}
# A fixed seed and a fixed number of inputs per harness make a run repeatable (the same inputs
# on every machine), so CI fails on a regression, not on luck; FUZZ_RUNS=-1 fuzzes for the
# time alone, with a random seed, to look for new crashes.
runs=${FUZZ_RUNS:-4000}
seed=${FUZZ_SEED:-1}
harnesses=(scenario world mesh voxel movingai)
# The batch folder's readers need the batch room, which only a sanitizer build has.
[ -n "${FUZZ_BUILD_DIR:-}" ] && harnesses+=(batch_folder)

if [ -z "${FUZZ_BUILD_DIR:-}" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DUAVSIM_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++-14 \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" >/dev/null
fi
cmake --build "$build" --parallel "$(($(nproc) + 1))" --target "${harnesses[@]/%/_fuzz}"

export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1
mkdir -p "$build/artifacts"
for h in "${harnesses[@]}"; do
  corpus=$build/corpus/$h
  mkdir -p "$corpus"
  cp -n "$root"/tests/fuzz/corpus/"$h"/* "$corpus"/ 2>/dev/null || true
  case $h in
    scenario) cp -n "$root"/scenarios/*.yaml "$corpus"/ ;;
    world) cp -n "$root"/worlds/*.yaml "$corpus"/ ;;
    mesh) for m in "$root"/meshes/*.obj; do
            [[ $(stat -c %s "$m") -lt 20000 ]] && { printf '\0'; cat "$m"; } >"$corpus/$(basename "$m")"
          done ;;
  esac
  regressions=$root/tests/fuzz/regressions/$h
  if compgen -G "$regressions/*" >/dev/null; then
    echo "== $h: replaying $(ls "$regressions" | wc -l) saved crashes"
    "$build/tests/fuzz/${h}_fuzz" -rss_limit_mb=2048 -timeout=10 "$regressions"/*
  fi
  # The mesh harness (assimp) is about 5 times slower per input than the others.
  harness_runs=$runs
  [ "$h" = mesh ] && harness_runs=$((runs / 5))
  if [ "$runs" = -1 ]; then
    bound=(-max_total_time="$seconds")
  else
    bound=(-runs="$harness_runs" -seed="$seed" -max_total_time="$((seconds * 5))")
  fi
  echo "== $h: fuzzing (${bound[*]})"
  "$build/tests/fuzz/${h}_fuzz" "${bound[@]}" -rss_limit_mb=2048 -timeout=10 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="$build/artifacts/${h}-" "$corpus" \
    2>"$build/$h.log" || { tail -n 40 "$build/$h.log"; exit 1; }
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$build/$h.log" | tr '\n' ' '
  echo
done
echo "fuzz: no crash in ${#harnesses[@]} harnesses"
