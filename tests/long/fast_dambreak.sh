#!/usr/bin/env bash
# make test-long: the fast mode against the exact mode over a long run
# (issue 15): the default dam break (inputs/dambreak.txt, 1 s, about 6300
# steps) by `msph solve` and by `msph solve --fast --threads 2`, judged on
# physical metrics with tolerances fixed before the first comparison:
#   front: the largest x of the fluid particles in every PART frame while
#          the front is short of the right wall (x < 0.95 LX), then the
#          run-up: the largest z of the fluid within 0.1 m of that wall;
#          |fast - exact| <= 2 dx at every frame;
#   ENERGY: kinetic and potential energy of the fluid at every record;
#          |fast - exact| <= 5 % of the range of the exact curve.
# Ends with "N passed, N failed".
set -u
. "$(dirname "$0")/../tools/common.sh"
deck=${DECK:-$REPO/inputs/dambreak.txt}
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
mkdir -p "$w/gen" && (cd "$w/gen" && "$BIN/msph" gen "$deck" > gen.log) || { fail "fast_dambreak: generator failed"; echo "0 passed, 1 failed"; exit 1; }
cp -r "$w/gen" "$w/exact"; cp -r "$w/gen" "$w/fast"
(cd "$w/exact" && "$BIN/msph" solve > solve.log 2>&1) & pe=$!
(cd "$w/fast" && "$BIN/msph" solve --fast --threads 2 > solve.log 2>&1) & pf=$!
wait $pe; re=$?; wait $pf; rf=$?
if [ $re -ne 0 ] || [ $rf -ne 0 ]; then fail "fast_dambreak: a run failed (exact $re, fast $rf)"; echo "0 passed, 1 failed"; exit 1; fi
read -r lx lz < <(awk 'NR==17 {gsub(","," "); print $1, $2}' "$deck")
dx=$(awk 'NR==18 {split($1,a,","); print a[1]}' "$deck")
nb=$(awk 'NR==27 {print $1}' "$w/gen/INDAT")
log=$w/results
pass() { echo "PASS $*" | tee -a "$w/out"; }
fail() { echo "FAIL $*" | tee -a "$w/out"; FAILED=1; }
: > "$w/out"
# front FILE: the front (or run-up) metric of one PART file
front() {
  awk -v nb="$nb" -v lx="$lx" 'NR > nb {if ($1 > xm) xm = $1; if ($1 > lx - 0.1 && $2 > zm) zm = $2}
    END {if (xm < 0.95 * lx) print "front", xm; else print "runup", zm}' "$1"
}
nf=0; bad=0; worst=0
for f in $(cd "$w/exact" && ls PART_*); do
  read -r ke ve < <(front "$w/exact/$f"); read -r kf vf < <(front "$w/fast/$f")
  d=$(awk -v a="$ve" -v b="$vf" 'BEGIN {d = a - b; print (d < 0 ? -d : d)}')
  nf=$((nf + 1))
  worst=$(awk -v a="$worst" -v b="$d" 'BEGIN {print (b > a ? b : a)}')
  if [ "$ke" != "$kf" ] || awk -v d="$d" -v t="$dx" 'BEGIN {exit !(d > 2 * t)}'; then
    bad=$((bad + 1)); echo "  $f: exact $ke $ve, fast $kf $vf" >> "$log"
  fi
done
if [ $bad -eq 0 ]; then pass "fast_dambreak: front and run-up within 2 dx = $(awk -v t="$dx" 'BEGIN {print 2*t}') m at all $nf frames (largest difference $worst m)"
else fail "fast_dambreak: front or run-up over 2 dx at $bad of $nf frames: $(head -3 "$log" | tr '\n' ' ')"; fi
# ENERGY: columns 2 (kinetic) and 3 (potential) of the fluid
res=$(paste "$w/exact/ENERGY" "$w/fast/ENERGY" | awk '
  NF == 14 {n++; for (c = 2; c <= 3; c++) {e[c, n] = $c; f[c, n] = $(c + 7);
    if (n == 1 || $c > mx[c]) mx[c] = $c; if (n == 1 || $c < mn[c]) mn[c] = $c}}
  END {ok = 1; for (c = 2; c <= 3; c++) {r = mx[c] - mn[c]; w[c] = 0
         for (k = 1; k <= n; k++) {d = e[c, k] - f[c, k]; if (d < 0) d = -d; if (d / r > w[c]) w[c] = d / r}
         if (w[c] > 0.05) ok = 0}
       printf "%d %d %.2e %.2e\n", ok, n, w[2], w[3]}')
read -r ok n wk wp <<< "$res"
if [ "$ok" = 1 ] && [ "$n" -gt 10 ]; then pass "fast_dambreak: ENERGY kinetic and potential within 5 % of their range at all $n records (largest: kinetic $wk, potential $wp of the range)"
else fail "fast_dambreak: ENERGY over 5 % of the range (kinetic $wk, potential $wp; $n records)"; fi
echo "$(grep -c '^PASS' "$w/out") passed, $(grep -c '^FAIL' "$w/out") failed"
[ "$FAILED" -eq 0 ]
