#!/usr/bin/env bash
# bench.sh -- (make bench) legacy_f's SPHYSICS_2D against msph solve on the
# same run folder: the default dam break (inputs/dambreak.txt, or $DECK),
# $RUNS (default 3) alternating runs of each, wall time of every run, and
# per program the median, particle-steps per second and the ratio
# legacy_f / msph of the medians (> 1: msph is faster).  Both programs must
# produce identical files, or the timing is void.
set -u
. "$(dirname "$0")/common.sh"
deck=${DECK:-$REPO/inputs/dambreak.txt}
runs=${RUNS:-3}
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
mkdir -p "$w/gen" && (cd "$w/gen" && "$BIN/SPHYSICSgen_2D" < "$deck" > gen.log) || { echo "bench: generator failed" >&2; exit 1; }
np=$(awk 'NR==26 {print $1}' "$w/gen/INDAT")
now() { date +%s.%N; }
declare -a tf tc
for k in $(seq 1 "$runs"); do
  for prog in legacy_f msph; do
    d=$w/$prog.$k; cp -r "$w/gen" "$d"
    t0=$(now)
    if [ $prog = legacy_f ]; then (cd "$d" && "$BIN/SPHYSICS_2D" > solve.log)
    else (cd "$d" && "$BIN/msph" solve --quiet > solve.log); fi || { echo "bench: $prog failed" >&2; exit 1; }
    t=$(awk -v a="$(now)" -v b="$t0" 'BEGIN {print a - b}')
    printf 'run %d %-8s %8.2f s\n' "$k" "$prog" "$t"
    [ $prog = legacy_f ] && tf+=("$t") || tc+=("$t")
  done
  for f in $(cd "$w/legacy_f.$k" && ls | grep -v '\.log$'); do
    cmp -s "$w/legacy_f.$k/$f" "$w/msph.$k/$f" || { echo "bench: $f differs between legacy_f and msph: timing void" >&2; exit 1; }
  done
  rm -rf "$w/msph.$k"
  [ $k -gt 1 ] && rm -rf "$w/legacy_f.$k"
done
steps=$(awk 'NR==1 {print $1}' "$w/legacy_f.1/RESTART")
steps_end=$(grep -o 'End: *[0-9]*' "$w/legacy_f.1/solve.log" | awk '{print $2}')
[ -n "$steps_end" ] && steps=$steps_end
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
mf=$(median "${tf[@]}"); mc=$(median "${tc[@]}")
echo "deck $(basename "$deck"): $np particles, $steps steps, $runs alternating runs each, outputs identical"
rate() { awk -v n="$np" -v s="$steps" -v t="$1" 'BEGIN {printf "%.3g", n * s / t}'; }
printf 'legacy_f SPHYSICS_2D  median %8.2f s  %10s particle-steps/s\n' "$mf" "$(rate "$mf")"
printf 'msph solve            median %8.2f s  %10s particle-steps/s\n' "$mc" "$(rate "$mc")"
printf 'ratio legacy_f / msph = %s\n' "$(awk -v a="$mf" -v b="$mc" 'BEGIN {printf "%.3f", a / b}')"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load $(cut -d' ' -f1-3 /proc/loadavg)"
