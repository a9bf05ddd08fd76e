#!/usr/bin/env bash
# bench.sh -- (make bench) the speed table of issue 15 item 4 (docs/performance.md):
# the dam-break bench decks inputs/bench/bench_$SIZE.txt (SIZES, default
# "5k 20k 80k 1250k"; inputs/bench/README.md) through legacy_f's SPHYSICS_2D,
# msph solve (exact), msph solve --threads 2, msph solve --fast --threads 1
# and msph solve --fast --threads 2; $RUNS (default 3) rounds, each program
# once per round on a fresh copy of the generated folder, in alternating
# order (forward in odd rounds, backward in even ones); wall and user CPU
# time of every run (/usr/bin/time).  Per size and program: the medians,
# microseconds per particle-step, million pair evaluations per second (an
# estimate from the initial and final configurations: tests/tools/count_pairs.c)
# and the ratios of the medians against legacy_f (> 1: faster than legacy_f)
# and against msph exact; for msph also nanoseconds per pair evaluation
# from its own clock of the steps and filters (the summary line "steps and
# filters": start-up and output excluded), comparable between sizes.
# Checks: every exact run (msph serial and --threads 2, legacy_f in later
# rounds) gives the same bytes as the first legacy_f run (where legacy_f can
# run the deck; otherwise as the first msph exact run): if not, no ratio is
# printed for that size; the fast serial run gives the same bytes run after
# run.  Programs the msph binary does not have (its usage answer to the
# option) are shown as "n/a (not built)".  Exit 1 when a program fails or a
# check does.
set -u
. "$(dirname "$0")/common.sh"
. "$(dirname "$0")/count_pairs_build.sh"
sizes=${SIZES:-5k 20k 80k 1250k}
decks=${BENCH_DECKS:-$REPO/inputs/bench}   # another folder of bench_*.txt (tests of this script)
runs=${RUNS:-3}
case $runs in ''|*[!0-9]*|0) echo "bench: RUNS=$runs: a positive whole number, please" >&2; exit 1 ;; esac
die() { echo "bench: $*" >&2; exit 1; }
# legacy_f's fixed array limits (legacy_f/common.2D; the solver stops at
# np >= npar or nb >= nb_max: spec file-formats.md 2.1)
npar=$(grep -o 'npar *= *[0-9]*' "$REPO/legacy_f/common.2D" | head -1 | grep -o '[0-9]*$')
nbmax=$(grep -o 'nb_max *= *[0-9]*' "$REPO/legacy_f/common.2D" | head -1 | grep -o '[0-9]*$')
[ -n "$npar" ] && [ -n "$nbmax" ] || die "no npar, nb_max in legacy_f/common.2D"
for p in SPHYSICSgen_2D SPHYSICS_2D msph; do [ -x "$BIN/$p" ] || die "$BIN/$p missing (make first)"; done
[ -x /usr/bin/time ] || die "/usr/bin/time missing (Debian package time)"
count_pairs_build || die "cannot compile tests/tools/count_pairs.c"

w=$(tmpdir)
trap 'rm -rf "$w"' EXIT
trap 'exit 1' INT TERM HUP
load_before=$(cut -d' ' -f1-3 /proc/loadavg)

# the programs: id, label, msph solve options ("" for legacy_f)
progs=(legacy_f exact exact_t2 fast_t1 fast_t2)
declare -A label opts avail
label=([legacy_f]="legacy_f" [exact]="msph exact" [exact_t2]="msph exact -t 2"
       [fast_t1]="msph fast -t 1" [fast_t2]="msph fast -t 2")
opts=([exact]="" [exact_t2]="--threads 2" [fast_t1]="--fast --threads 1" [fast_t2]="--fast --threads 2")
# an option msph does not know gets the usage text; in an empty folder a
# known one gets "cannot open INDAT"
probe=$w/probe; mkdir "$probe"
for p in "${progs[@]}"; do
  [ $p = legacy_f ] && { avail[$p]=1; continue; }
  # shellcheck disable=SC2086
  ans=$(cd "$probe" && "$BIN/msph" solve ${opts[$p]} 2>&1 </dev/null)
  if grep -qiE 'usage:|unknown option|unrecognized' <<< "$ans"; then avail[$p]=0; else avail[$p]=1; fi
  rm -rf "${probe:?}"/*
done

# run_one SIZE PROG ROUND: one timed run in $w/SIZE/PROG.ROUND; prints the
# per-run line, sets wall user steps
run_one() {
  local s=$1 p=$2 k=$3 d=$w/$1/$2.$3 rc
  cp -r "$w/$s/gen" "$d"
  if [ $p = legacy_f ]; then
    (cd "$d" && /usr/bin/time -f '%e %U' -o ../time.$p.$k "$BIN/SPHYSICS_2D" > solve.log 2>&1)
  else
    # shellcheck disable=SC2086
    (cd "$d" && /usr/bin/time -f '%e %U' -o ../time.$p.$k "$BIN/msph" solve ${opts[$p]} > solve.log 2>&1)
  fi
  rc=$?
  if [ $rc -ne 0 ]; then
    echo "bench: ${label[$p]} failed on bench_$s.txt (exit $rc); the end of its output:" >&2
    tail -5 "$d/solve.log" >&2
    exit 1
  fi
  read -r wall user < <(tail -1 "$w/$s/time.$p.$k")
  comp=$(sed -n 's/^msph: steps and filters \([0-9.]*\) s.*/\1/p' "$d/solve.log")
  if [ $p = legacy_f ]; then steps=$(grep -o 'End: *[0-9]*' "$d/solve.log" | awk '{print $2}')
  else steps=$(grep -o 'msph: [0-9]* steps' "$d/solve.log" | awk '{print $2}'); fi
  [ -n "$steps" ] || steps=$(awk 'NR == 1 {print $1}' "$d/RESTART")
  printf 'run %d %-6s %-16s wall %8.2f s  user %8.2f s  %6s steps\n' "$k" "$s" "${label[$p]}" "$wall" "$user" "$steps"
}
# same_files A B: prints the first file (of either folder, logs aside) whose bytes differ
same_files() {
  local f
  for f in $( (cd "$1" && ls; cd "$2" && ls) | grep -v '\.log$' | sort -u); do
    cmp -s "$1/$f" "$2/$f" || { echo "$f"; return; }
  done
}
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
# pairs_of DIR FILE: the pair count of one configuration
pairs_of() { "$COUNT_PAIRS" "$1/INDAT" "$1/$2" | grep -o 'pairs=[0-9]*' | head -1 | cut -d= -f2; }

rows=()      # the table rows, printed at the end
notes=()     # the checks, per size
bad=0
for s in $sizes; do
  deck=$decks/bench_$s.txt
  [ -f "$deck" ] || die "no deck $deck (SIZES: the names of $decks/bench_*.txt)"
  mkdir -p "$w/$s/gen"
  # legacy_f's generator where it can, msph gen beyond its limits
  if (cd "$w/$s/gen" && "$BIN/SPHYSICSgen_2D" < "$deck" > gen.log 2>&1); then gen=SPHYSICSgen_2D
  else
    rm -rf "$w/$s/gen" && mkdir -p "$w/$s/gen"
    (cd "$w/$s/gen" && "$BIN/msph" gen --quiet "$deck" > gen.log 2>&1) ||
      die "bench_$s.txt: both generators failed: $(tail -1 "$w/$s/gen/gen.log")"
    gen="msph gen"
  fi
  np=$(awk 'NR == 26 {print $1}' "$w/$s/gen/INDAT")
  nb=$(awk 'NR == 27 {print $1}' "$w/$s/gen/INDAT")
  ialg=$(awk 'NR == 2 {print $1}' "$w/$s/gen/INDAT")
  evals=2; [ "$ialg" = 2 ] && evals=1     # force evaluations per step (spec algorithm.md 9)
  echo "bench_$s.txt: $np particles ($nb boundary), generated by $gen"
  legacy_ok=1; [ "$np" -ge "$npar" ] || [ "$nb" -ge "$nbmax" ] && legacy_ok=0
  [ $legacy_ok = 1 ] || echo "legacy_f: cannot run (npar limit $npar, nb_max $nbmax; $np particles, $nb boundary)"
  order=()
  for p in "${progs[@]}"; do
    [ "${avail[$p]}" = 1 ] || continue
    [ $p = legacy_f ] && [ $legacy_ok = 0 ] && continue
    order+=("$p")
  done
  [ ${#order[@]} -gt 0 ] || die "bench_$s.txt: no program can run it"
  ref=${order[0]}   # legacy_f where it runs, else msph exact
  case $ref in legacy_f|exact) ;; *) die "bench_$s.txt: neither legacy_f nor msph exact runs it" ;; esac
  declare -A W=() U=() S=() C=()
  differ="" fastnd=""
  for k in $(seq 1 "$runs"); do
    seq_k=("${order[@]}")
    if [ $((k % 2)) = 0 ]; then seq_k=(); for ((i = ${#order[@]} - 1; i >= 0; i--)); do seq_k+=("${order[i]}"); done; fi
    for p in "${seq_k[@]}"; do
      run_one "$s" "$p" "$k"
      W[$p]="${W[$p]:-} $wall"; U[$p]="${U[$p]:-} $user"; [ "$k" = 1 ] && S[$p]=$steps
      [ -n "$comp" ] && C[$p]="${C[$p]:-} $comp"
    done
    # the checks of this round; the first round's folders of the exact
    # reference and of fast -t 1 are kept as the references
    for p in "${seq_k[@]}"; do
      d=$w/$s/$p.$k
      case $p in
        legacy_f|exact|exact_t2)
          if [ "$p.$k" != "$ref.1" ]; then
            f=$(same_files "$w/$s/$ref.1" "$d")
            [ -n "$f" ] && [ -z "$differ" ] && differ="$f differs between ${label[$ref]} and ${label[$p]} (round $k)"
          fi ;;
        fast_t1)
          if [ "$k" != 1 ]; then
            f=$(same_files "$w/$s/fast_t1.1" "$d")
            [ -n "$f" ] && [ -z "$fastnd" ] && fastnd="$f differs between rounds 1 and $k"
          fi ;;
      esac
    done
    for p in "${seq_k[@]}"; do
      [ "$p.$k" = "$ref.1" ] || [ "$p.$k" = fast_t1.1 ] || [ "$p.$k" = fast_t2.1 ] || rm -rf "$w/$s/$p.$k"
    done
  done
  # fast -t 1 is run twice at least (determinism), untimed when RUNS=1
  if [ "${avail[fast_t1]}" = 1 ] && [ "$runs" = 1 ]; then
    d=$w/$s/fast_t1.x; cp -r "$w/$s/gen" "$d"
    (cd "$d" && "$BIN/msph" solve --fast --threads 1 > solve.log 2>&1) || die "msph fast -t 1 failed on bench_$s.txt (second run)"
    f=$(same_files "$w/$s/fast_t1.1" "$d"); [ -n "$f" ] && fastnd="$f differs between two runs"
    rm -rf "$d"
  fi
  # the pair evaluations per force evaluation: the mean of the initial
  # (IPART) and final (EPART, else the last PART) configurations of the
  # exact reference run
  last=EPART; [ -f "$w/$s/$ref.1/EPART" ] || last=$(cd "$w/$s/$ref.1" && ls PART_* 2>/dev/null | tail -1)
  p0=$(pairs_of "$w/$s/gen" IPART) || die "count_pairs failed on bench_$s.txt IPART"
  p1=$p0; [ -n "$last" ] && { p1=$(pairs_of "$w/$s/$ref.1" "$last") || die "count_pairs failed on $last"; }
  ppe=$(awk -v a="$p0" -v b="$p1" 'BEGIN {printf "%.0f", (a + b) / 2}')
  notes+=("bench_$s.txt: pair evaluations (estimate from the configurations, tests/tools/count_pairs.c): $p0 in IPART, $p1 in $last, mean $ppe per force evaluation, $evals force evaluations per step")
  # the checks
  if [ -n "$differ" ]; then notes+=("bench_$s.txt: outputs differ: no ratio ($differ)"); bad=1
  else
    ex=$(for p in legacy_f exact exact_t2; do [[ " ${order[*]} " == *" $p "* ]] && printf '%s, ' "${label[$p]}"; done | sed 's/, $//')
    if [[ $ex == *,* ]] || [ "$runs" -gt 1 ]; then notes+=("bench_$s.txt: exact outputs identical ($ex, $runs rounds)")
    else notes+=("bench_$s.txt: one exact run only ($ex): no exact outputs to compare"); fi
  fi
  if [ "${avail[fast_t1]}" = 1 ]; then
    if [ -n "$fastnd" ]; then notes+=("bench_$s.txt: msph fast -t 1 NOT deterministic: $fastnd"); bad=1
    else
      f=$(same_files "$w/$s/$ref.1" "$w/$s/fast_t1.1"); [ -n "$f" ] && f="differ (first: $f)" || f=identical
      notes+=("bench_$s.txt: msph fast -t 1 deterministic (the same bytes in every run); its outputs against the exact ones: $f")
      if [ "${avail[fast_t2]}" = 1 ]; then
        f=$(same_files "$w/$s/fast_t1.1" "$w/$s/fast_t2.1"); [ -n "$f" ] && f="differ (first: $f)" || f=identical
        notes+=("bench_$s.txt: msph fast -t 2 outputs against fast -t 1: $f")
      fi
    fi
  fi
  rm -rf "${w:?}/$s"
  # the rows
  lw=""; lu=""; ew=""
  [ $legacy_ok = 1 ] && { lw=$(median ${W[legacy_f]}); lu=$(median ${U[legacy_f]}); }
  [ "${avail[exact]}" = 1 ] && ew=$(median ${W[exact]})
  for p in "${progs[@]}"; do
    if [ "${avail[$p]}" = 0 ]; then rows+=("$(printf '%-6s|%8s|%6s| %-16s| %s' "$s" "$np" "" "${label[$p]}" "n/a (not built)")"); continue; fi
    if [ $p = legacy_f ] && [ $legacy_ok = 0 ]; then rows+=("$(printf '%-6s|%8s|%6s| %-16s| %s' "$s" "$np" "" "${label[$p]}" "cannot run (npar limit $npar)")"); continue; fi
    mw=$(median ${W[$p]}); mu=$(median ${U[$p]}); st=${S[$p]}
    mc=-; [ -n "${C[$p]:-}" ] && mc=$(median ${C[$p]})
    rl="-"; rlu="-"; re="-"
    [ -n "$lw" ] && rl=$(awk -v a="$lw" -v b="$mw" 'BEGIN {printf "%.3f", a / b}') && rlu=$(awk -v a="$lu" -v b="$mu" 'BEGIN {printf "%.3f", a / b}')
    [ -n "$ew" ] && re=$(awk -v a="$ew" -v b="$mw" 'BEGIN {printf "%.3f", a / b}')
    rat=$(printf '%-6s| %-6s| %s' "$rl" "$rlu" "$re")
    [ -n "$differ" ] && rat="outputs differ: no ratio"
    [ -n "$fastnd" ] && [[ $p == fast_* ]] && rat="not deterministic: no ratio"
    rows+=("$(awk -v s="$s" -v n="$np" -v st="$st" -v l="${label[$p]}" -v mw="$mw" -v mu="$mu" -v ppe="$ppe" -v ev="$evals" \
                  -v rat="$rat" -v mc="$mc" 'BEGIN {
      npp = mc == "-" ? "      -" : sprintf("%7.1f", 1e9 * mc / (ppe * ev * st))
      printf "%-6s|%8d|%6d| %-16s|%8.2f |%8.2f |%8.3f |%8.3f |%8.1f |%8.1f | %s | %s",
             s, n, st, l, mw, mu, 1e6 * mw / (n * st), 1e6 * mu / (n * st), ppe * ev * st / mw / 1e6, ppe * ev * st / mu / 1e6, npp, rat}')")
  done
  unset W U S C
done

echo
echo "size  |particles| steps| program         | wall s  | user s  |us/p-step|us/p-step| M pair eval/s     | ns/pair | ratio vs legacy_f | ratio vs"
echo "      |         |      |                 | median  | median  |  (wall) |  (user) |  (wall) |  (user) | (steps) | wall  | user  | exact (wall)"
printf '%s\n' "${rows[@]}"
echo
printf '%s\n' "${notes[@]}"
echo "medians of $runs alternating rounds; ratios: the other program's median / this one's (> 1: this one is faster);"
echo "ns/pair (steps): msph's clock of its steps and filters (start-up and output excluded; its summary line) / the estimated pair evaluations, median"
echo "M pair eval/s: the estimated pair evaluations of the run (pairs per force evaluation x force evaluations per step x steps) / median wall or user time"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load average before $load_before, after $(cut -d' ' -f1-3 /proc/loadavg)"
[ $bad = 0 ] || { echo "bench: a check failed (above)" >&2; exit 1; }
