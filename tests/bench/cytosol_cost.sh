#!/usr/bin/env bash
# What the cytosol's step costs as dt grows: the target point of results/performance-motile.md
# (rotation start, kC 0.04, k_sigma 0, the shipped scene at `default`, 1000 s unless END is
# given) with the cytosol (s, in) sub-cycled (`subcycled_cytosol`, explicit sub-steps: their
# number grows as dt) or super-stepped (`legendre_cytosol`, one RKL2 step of a few stages: their
# number grows as sqrt(dt)), each at the shipped tolerance (dt from the error estimate) and at
# tolerance 0.5 (dt at the stability limit of the explicit cortical diffusion). Each variant
# REPEATS times, the variants alternating so that all see the same machine. Writes the table to
# OUT (default results/cytosol-cost.md) and prints it.
#   tests/bench/cytosol_cost.sh AMOEBA [REPEATS=3] [END=1000] [OUT]
# The binary must sit in its build tree (it finds the stored profiles from there).
set -euo pipefail
bin=$1 repeats=${2:-3} end=${3:-1000}
here=$(cd "$(dirname "$0")/../.." && pwd)
# shellcheck source=lib.sh
. "$here/tests/bench/lib.sh"
out=${4:-$here/results/cytosol-cost.md}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
variants=(subcycled_cytosol-default legendre_cytosol-default subcycled_cytosol-0.5
          legendre_cytosol-0.5)
for v in "${variants[@]}"; do
  python3 - "$here/engine/scenes/motile.json" "$end" "$v" > "$work/$v.json" <<'PY'
import json, sys
scene = json.load(open(sys.argv[1]))
scheme, tolerance = sys.argv[3].split("-")
scene["initial"] = {"profile": "rotation"}
scene["time"] = dict(scene.get("time", {}), end=float(sys.argv[2]))
if tolerance != "default":
    scene["time"]["tolerance"] = float(tolerance)
scene["effects"]["diffusion"] = {"scheme": scheme}
print(json.dumps(scene, indent=1))
PY
done

declare -A wall user steps dt per_step diffusion speed elongation
for r in $(seq 1 "$repeats"); do
  for v in "${variants[@]}"; do
    dir="$work/$v-$r"
    timed_run "$bin" "$work/$v.json" "$dir" "$work/log"
    read -r w u < "$work/log.time"
    wall[$v]+="$w "
    user[$v]+="$u "
    steps[$v]=$(steps_of "$work/log")
    diffusion[$v]+="$(awk '$1 == "diffusion" {print $2; exit}' "$work/log") "
    if [[ $r == 1 ]]; then
      dt[$v]=$(grep -o 'dt: median [0-9.e-]* s' "$work/log" | head -1 | awk '{print $3}')
      "$bin" analyze "$dir/run.h5" > "$dir/analysis.json" 2> /dev/null || true
      read -r per_step[$v] speed[$v] elongation[$v] < <(python3 - "$dir" <<'PY'
import json, sys, h5py
run = sys.argv[1]
a = h5py.File(run + "/run.h5", "r")["effects/diffusion"].attrs
per = a.get("substeps_per_step", a.get("stages_per_step"))
try:
    m = json.load(open(run + "/analysis.json"))["metrics"]
    print("%.1f %.4f %.4f" % (per, m["mean_speed"], m["mean_elongation"]))
except (ValueError, KeyError, TypeError):  # too short a run to classify
    print("%.1f ? ?" % per)
PY
)
    fi
  done
done
version=$("$bin" --version | head -1)

describe() {
  case $1 in
    subcycled_cytosol-default) echo "sub-cycled (shipped), tolerance 1e-3" ;;
    legendre_cytosol-default) echo "RKL2 super-step, tolerance 1e-3" ;;
    subcycled_cytosol-0.5) echo "sub-cycled, tolerance 0.5 (stability-limited)" ;;
    legendre_cytosol-0.5) echo "RKL2 super-step, tolerance 0.5 (stability-limited)" ;;
  esac
}
{
  echo "# What the cytosol's step costs as dt grows"
  echo
  echo "Made by \`tests/bench/cytosol_cost.sh AMOEBA $repeats $end\` with $version, one run"
  echo "at a time on a $(nproc)-core machine, $(date -u +%Y-%m-%d); the variants alternate, $repeats runs each."
  echo "Point: rotation start, kC 0.04, k_sigma 0, the shipped scene at \`default\`, $end s"
  echo "simulated, one process. Wall and user seconds of the whole \`amoeba run\` and the"
  echo "diffusion effect's own wall timer (all four species), medians; the cytosol's work per step"
  echo "(sub-steps or stages, per species), the median dt and the runner's mean speed and"
  echo "elongation of the first run (\`amoeba analyze\`)."
  echo
  echo "| cytosol, dt from | steps | median dt s | cytosol sub-steps or stages / step | diffusion s (median) | wall s (runs) | median user s | user s per simulated s | cost / shipped | mean speed (um/s) | mean elongation |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|"
  base=$(echo "${user[subcycled_cytosol-default]}" | median)
  for v in "${variants[@]}"; do
    mu=$(echo "${user[$v]}" | median)
    md=$(echo "${diffusion[$v]}" | median)
    read -r per ratio < <(per_and_ratio "$mu" "$end" "$base")
    echo "| $(describe "$v") | ${steps[$v]} | ${dt[$v]} | ${per_step[$v]} | $md | ${wall[$v]}| $mu | $per | ${ratio}x | ${speed[$v]} | ${elongation[$v]} |"
  done
} > "$work/table.md"
install_table "$work/table.md" "$out"
