# Shared by the bench scripts (sourced).
# The median of the numbers on stdin, one or more per line (the middle one; the upper middle of
# an even count).
median() { tr ' ' '\n' | grep . | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
# The step count `amoeba run` reports ("... in N steps") in the log file $1: the last one.
steps_of() { grep -o 'in [0-9]* steps' "$1" | tail -1 | tr -dc 0-9; }
