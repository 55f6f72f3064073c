#!/usr/bin/env bash
# What the flow's larger box costs: the target point of results/performance-motile.md
# (rotation start, kC 0.04, k_sigma 0, `default`, 1000 s unless END is given) in the 16 um box
# with the flow's periodic images treated four ways (effects.flow mean_flow periodic or
# unbounded, padding 1 or 2; core/flow_solver.hpp), and in the plain 32 um box at the same h
# (N = 128) that padding 2 stands in for. Each variant REPEATS times, the variants alternating
# so that all see the same machine. Writes the table to OUT (default
# results/flow-images-cost.md) and prints it.
#   tests/bench/flow_images_cost.sh AMOEBA [REPEATS=3] [END=1000] [OUT]
# The binary must sit in its build tree (it finds the stored profiles from there).
set -euo pipefail
bin=$1 repeats=${2:-3} end=${3:-1000}
here=$(cd "$(dirname "$0")/../.." && pwd)
# shellcheck source=lib.sh
. "$here/tests/bench/lib.sh"
out=${4:-$here/results/flow-images-cost.md}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
variants=(periodic-1 unbounded-1 periodic-2 unbounded-2 box32)
for v in "${variants[@]}"; do
  python3 - "$here/engine/scenes/motile.json" "$end" "$v" > "$work/$v.json" <<'EOF'
import json, sys
scene = json.load(open(sys.argv[1]))
scene["initial"] = {"profile": "rotation"}
scene["time"] = dict(scene.get("time", {}), end=float(sys.argv[2]))
variant = sys.argv[3]
if variant == "box32":
    scene["domain"]["L"] = 32.0
    scene["effects"]["flow"].update(mean_flow="periodic", padding=1)
else:
    mean, padding = variant.split("-")
    scene["effects"]["flow"].update(mean_flow=mean, padding=int(padding))
print(json.dumps(scene, indent=1))
EOF
done

declare -A wall user steps speed
for r in $(seq 1 "$repeats"); do
  for v in "${variants[@]}"; do
    dir="$work/$v-$r"
    timed_run "$bin" "$work/$v.json" "$dir" "$work/log"
    read -r w u < "$work/log.time"
    wall[$v]+="$w "
    user[$v]+="$u "
    steps[$v]=$(steps_of "$work/log")
    if [[ $r == 1 ]]; then
      "$bin" analyze "$dir/run.h5" > "$dir/analysis.json" 2> /dev/null || true
      speed[$v]=$(python3 -c '
import json, sys
m = json.load(open(sys.argv[1]))["metrics"]
print("%.3g" % m["mean_speed"])' "$dir/analysis.json" 2>/dev/null || echo "?")
    fi
  done
done
version=$("$bin" --version | head -1)

describe() {
  case $1 in
    periodic-1) echo "16 um, periodic (the flow of the older sweeps)" ;;
    unbounded-1) echo "16 um, mean_flow unbounded" ;;
    periodic-2) echo "16 um, padding 2 (a 32 um fluid)" ;;
    unbounded-2) echo "16 um, mean_flow unbounded + padding 2 (as shipped)" ;;
    box32) echo "32 um box (N = 128), periodic" ;;
  esac
}
{
  echo "# What the flow's larger box costs"
  echo
  echo "Made by \`tests/bench/flow_images_cost.sh AMOEBA $repeats $end\` with $version, one run"
  echo "at a time on a $(nproc)-core machine, $(date -u +%Y-%m-%d); the variants alternate, $repeats runs each. Point:"
  echo "rotation start, kC 0.04, k_sigma 0, \`default\`, $end s simulated, one process. Wall and"
  echo "user seconds of the whole \`amoeba run\`, medians; the mean speed of the first run"
  echo "(\`amoeba analyze\`)."
  echo
  echo "| variant | steps | wall s (runs) | median wall s | median user s | user s per simulated s | cost / periodic | mean speed (um/s) |"
  echo "|---|---|---|---|---|---|---|---|"
  base=$(echo "${user[periodic-1]}" | median)
  for v in "${variants[@]}"; do
    mw=$(echo "${wall[$v]}" | median)
    mu=$(echo "${user[$v]}" | median)
    read -r per ratio < <(per_and_ratio "$mu" "$end" "$base")
    echo "| $(describe "$v") | ${steps[$v]} | ${wall[$v]}| $mw | $mu | $per | ${ratio}x | ${speed[$v]} |"
  done
} > "$work/table.md"
install_table "$work/table.md" "$out"
