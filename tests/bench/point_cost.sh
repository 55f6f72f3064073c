#!/usr/bin/env bash
# The cost of one motile point, old build against new in the same session: the target point of
# results/performance-motile.md (rotation start, kC 0.04, k_sigma 0, `default`, 1000 s unless
# END is given) run REPEATS times by each `amoeba` binary, alternating so that both see the
# same machine. Writes the table to OUT (default results/point-cost.md) and prints it.
#   tests/bench/point_cost.sh OLD_AMOEBA NEW_AMOEBA [REPEATS=3] [END=1000] [OUT]
# Each binary must sit in its build tree (it finds the stored profiles from there).
set -euo pipefail
old=$1 new=$2 repeats=${3:-3} end=${4:-1000}
here=$(cd "$(dirname "$0")/../.." && pwd)
# shellcheck source=lib.sh
. "$here/tests/bench/lib.sh"
out=${5:-$here/results/point-cost.md}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 - "$here/engine/scenes/motile.json" "$end" > "$work/point.json" <<'EOF'
import json, sys
scene = json.load(open(sys.argv[1]))
scene["initial"] = {"profile": "rotation"}
scene["time"] = dict(scene.get("time", {}), end=float(sys.argv[2]))
print(json.dumps(scene, indent=1))
EOF

# A build is named by the run file's provenance (git describe and flags) of its first run.
declare -A wall user steps label
for r in $(seq 1 "$repeats"); do
  for which in old new; do
    bin=${!which}
    dir="$work/$which-$r"
    /usr/bin/time -f "%e %U" -o "$work/time" "$bin" run "$work/point.json" --out "$dir" \
      > "$work/log" 2>&1
    read -r w u < "$work/time"
    wall[$which]+="$w "
    user[$which]+="$u "
    steps[$which]=$(steps_of "$work/log")
    [[ -n ${label[$which]:-} ]] || label[$which]=$(/usr/bin/python3 -c '
import h5py, sys
v = h5py.File(sys.argv[1], "r").attrs["engine_version"]
print(v.decode() if isinstance(v, bytes) else v)' "$dir/run.h5" 2>/dev/null || echo "?")
  done
done

{
  echo "# Cost of one motile point: old build against new"
  echo
  echo "Made by \`tests/bench/point_cost.sh OLD NEW $repeats $end\` on $(nproc) cores,"
  echo "$(date -u +%Y-%m-%d); the two binaries alternate, $repeats runs each. Point: rotation"
  echo "start, kC 0.04, k_sigma 0, \`default\`, $end s simulated. Wall and user seconds of"
  echo "the whole \`amoeba run\` (start, output and the analysis-free run), medians."
  echo
  echo "| build | steps | wall s (runs) | median wall s | median user s | user s per simulated s |"
  echo "|---|---|---|---|---|---|"
  for which in old new; do
    bin=${!which}
    mw=$(echo "${wall[$which]}" | median)
    mu=$(echo "${user[$which]}" | median)
    per=$(awk -v u="$mu" -v e="$end" 'BEGIN {printf "%.4f", u / e}')
    echo "| $which (${label[$which]}) | ${steps[$which]} | ${wall[$which]}| $mw | $mu | $per |"
  done
  mo=$(echo "${user[old]}" | median) mn=$(echo "${user[new]}" | median)
  echo
  echo "Ratio old / new (median user seconds): $(awk -v a="$mo" -v b="$mn" 'BEGIN {printf "%.2f", a / b}')x."
} | tee "$out"
