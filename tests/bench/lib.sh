# Shared by the bench scripts (sourced).
# The median of the numbers on stdin, one or more per line (the middle one; the upper middle of
# an even count).
median() { tr ' ' '\n' | grep . | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
# The step count `amoeba run` reports ("... in N steps") in the log file $1: the last one.
steps_of() { grep -o 'in [0-9]* steps' "$1" | tail -1 | tr -dc 0-9; }
# "PER RATIO": user seconds $1 per simulated second (end $2), and as a multiple of base $3.
per_and_ratio() { awk -v u="$1" -v e="$2" -v b="$3" 'BEGIN {printf "%.4f %.2f\n", u / e, u / b}'; }
# Runs `$1 run $2 --out $3`, its output to log $4, "WALL USER" seconds to $4.time. A failed run
# prints its log to stderr and fails (set -e stops the script).
timed_run() {
  /usr/bin/time -f "%e %U" -o "$4.time" "$1" run "$2" --out "$3" > "$4" 2>&1 ||
    { cat "$4" >&2; return 1; }
}
# Puts the finished table $1 at $2 and prints it: written whole or not at all, so a failure
# before this leaves the committed table as it was.
install_table() { cp "$1" "$2" && cat "$2"; }
