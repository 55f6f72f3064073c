#!/usr/bin/env bash
# The cost of `amoeba report` (plots and movie of every point), old build against new in the
# same session: each binary builds the report of DB (e.g. results/default.db, the README sweep)
# REPEATS times, alternating so that both see the same machine; the old one with its default,
# the new one both with one point at a time (--jobs 1) and with its default (one point per
# core). Each build is named by its `amoeba version`. Writes the table to OUT (default
# results/report-cost.md) and prints it.
#   tests/bench/report_cost.sh OLD_AMOEBA NEW_AMOEBA DB [REPEATS=3] [OUT]
set -euo pipefail
old=$1 new=$2 db=$3 repeats=${4:-3}
here=$(cd "$(dirname "$0")/../.." && pwd)
# shellcheck source=lib.sh
. "$here/tests/bench/lib.sh"
out=${5:-$here/results/report-cost.md}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# OLD_NAME names a build older than `amoeba --version`.
old_version=${OLD_NAME:-$("$old" --version 2>/dev/null | head -1 || true)}
new_version=$("$new" --version 2>/dev/null | head -1 || true)
points=$(sqlite3 "file:$db?mode=ro" "SELECT count(*) FROM points WHERE state = 'finished'")

declare -A wall user
variants=(old new-1 new)
for r in $(seq 1 "$repeats"); do
  for v in "${variants[@]}"; do
    case $v in
      old) cmd=("$old" report) ;;
      new-1) cmd=("$new" report --jobs 1) ;;
      new) cmd=("$new" report) ;;
    esac
    /usr/bin/time -f "%e %U" -o "$work/time" "${cmd[@]}" --db "$db" -o "$work/report-$v-$r" \
      > "$work/log" 2>&1 || { cat "$work/log"; exit 1; }
    read -r w u < "$work/time"
    wall[$v]+="$w "
    user[$v]+="$u "
  done
done

# What the report looks like: the new build's last one, in the browser the report test uses.
shot=(chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1400,1700
      "--screenshot=$(dirname "$out")/report-index.png")
shot_command="chromium --headless --window-size=1400,1700 --screenshot=report-index.png index.html"
{
  echo "# Cost of the sweep report: old build against new"
  echo
  echo "Made by \`tests/bench/report_cost.sh OLD NEW $(basename "$db") $repeats\` on $(nproc) cores,"
  echo "$(date -u +%Y-%m-%d); the builds alternate, $repeats reports each, of a database of"
  echo "$points finished points (each: six plots and a movie of 201 frames for a 1000 s run)."
  echo "Wall seconds of the whole \`amoeba report\` (user seconds count this process only: the"
  echo "plots are drawn by its child processes), medians."
  echo
  echo "| build | wall s (reports) | median wall s | wall s per point |"
  echo "|---|---|---|---|"
  for v in "${variants[@]}"; do
    mw=$(echo "${wall[$v]}" | median)
    per=$(awk -v w="$mw" -v n="$points" 'BEGIN {printf "%.2f", w / n}')
    case $v in
      old) name="old ($old_version), its default" ;;
      new-1) name="new ($new_version), --jobs 1" ;;
      new) name="new ($new_version), default (--jobs $(nproc))" ;;
    esac
    echo "| $name | ${wall[$v]}| $mw | $per |"
  done
  mo=$(echo "${wall[old]}" | median) m1=$(echo "${wall[new-1]}" | median)
  mn=$(echo "${wall[new]}" | median)
  echo
  echo "Ratio old / new (median wall seconds), both at their default: $(awk -v a="$mo" -v b="$mn" 'BEGIN {printf "%.2f", a / b}')x; old at its default against new at one point at a time: $(awk -v a="$mo" -v b="$m1" 'BEGIN {printf "%.2f", a / b}')x."
  echo
  echo "\`report-index.png\`: the new build's last report, its index page in headless chromium"
  echo "(\`$shot_command\`)."
} | tee "$out"
"${shot[@]}" "file://$work/report-new-$repeats/index.html" >/dev/null 2>&1
