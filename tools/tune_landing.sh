#!/usr/bin/env bash
# Re-derives the position and attitude gains of scenarios/landing_apf_aco.yaml with uavsim tune,
# starting from the cascade preset's gains (docs/control.md), and prints the figures of
# docs/tune.md ("The landing scenario's gains"). Resumable: run it again after a kill.
# Usage: tools/tune_landing.sh [UAVSIM] [OUT]   (defaults build/release/apps/uavsim, out/tune_landing)
set -euo pipefail
cd "$(dirname "$0")/.."
uavsim=${1:-build/release/apps/uavsim}
out=${2:-out/tune_landing}
start=$(date +%s.%N)
"$uavsim" tune scenarios/landing_apf_aco.yaml \
  --set controller.position.kp.0=4.5 --set controller.position.kp.1=4.5 \
  --set controller.position.kp.2=4.5 --set controller.position.kd.0=4.5 \
  --set controller.position.kd.1=4.5 --set controller.position.kd.2=4.5 \
  --set controller.position.ki.0=0.5 --set controller.position.ki.1=0.5 \
  --set controller.position.ki.2=0.5 --set controller.position.integral_limit.0=1 \
  --set controller.position.integral_limit.1=1 --set controller.position.integral_limit.2=1 \
  --set controller.attitude.kp.0=10 --set controller.attitude.kp.1=10 \
  --param controller.position.kp.0,controller.position.kp.1=1:100:log \
  --param controller.position.kp.2=1:200:log \
  --param controller.position.kd.0,controller.position.kd.1=1:40:log \
  --param controller.position.kd.2=1:40:log \
  --param controller.position.ki.0,controller.position.ki.1=0.05:50:log \
  --param controller.position.ki.2=0.05:100:log \
  --param controller.attitude.kp.0,controller.attitude.kp.1=3:60:log \
  --objective 'metrics.tracking.final_horizontal_rmse_m.mean + metrics.tracking.final_vertical_rmse_m.mean + (1 - success_rate)' \
  --runs 20 --budget 60 --jobs 2 --out "$out" --quiet >/dev/null
end=$(date +%s.%N)
python3 - "$out" "$start" "$end" <<'PY'
import json, sys
out, start, end = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
t = json.load(open(f"{out}/tune.json"))
best = t["candidates"][t["best"]]
start_c = t["candidates"][0]
print(f"wall time of this call: {end - start:.0f} s; {len(t['candidates'])} candidates, "
      f"stopped by {t['stop_reason']}; best: candidate {t['best']}")
print("| parameter | start | best |\n|---|---|---|")
for p in t["inputs"]["params"]:
    print(f"| `{p['name']}` | {start_c['params'][p['name']]:.4g} | {best['params'][p['name']]:.4g} |")
print(f"| objective (tuning runs) | {start_c['objective']:.4g} | {best['objective']:.4g} |")
c = t["check"]
if c:
    print(f"\nfresh seeds: {c['runs']} runs each, base seed {c['seed']}, paired: {c['paired']}")
    print(f"objective: start {c['start']['objective']:.4g}, best {c['best']['objective']:.4g}; "
          f"success rate: start {c['start']['success_rate']:.4g}, best {c['best']['success_rate']:.4g}")
    print("| metric | median start | median best | best - start (95 %) | test | p |\n|---|---|---|---|---|---|")
    for name, m in c["metrics"].items():
        ci = m["median_difference_ci95"]
        print(f"| `{name}` | {m['a']['median']:.4g} | {m['b']['median']:.4g} | "
              f"{m['median_difference']:.4g} ({ci[0]:.4g} to {ci[1]:.4g}) | "
              f"{m['test']['name']} | {m['test']['p_value']:.3g} |")
PY
