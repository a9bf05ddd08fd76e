#!/usr/bin/env bash
# msph has no fixed particle limit (issue 4): a dam break of over a million
# particles (4 x 4 m box, dx = dz = 3 mm) generates and runs one time step;
# legacy_f refuses the same deck with the legacy limit.  Checks INDAT's np,
# the EPART row count and that every EPART value is finite.
set -u
. "$(dirname "$0")/tools/common.sh"
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
sed -e 's/^0.03,0.03\(\s\)/0.003,0.003\1/' -e 's/^0.03,1.0\(\s\)/0.003,2.3\1/' \
    -e 's/^0.03,2.0\(\s\)/0.003,2.0\1/' -e 's/^1.0,0.02\(\s\)/0.0001,1.0\1/' \
    "$REPO/inputs/dambreak.txt" > "$w/million.txt"
mkdir -p "$w/f" && (cd "$w/f" && "$BIN/SPHYSICSgen_2D" < "$w/million.txt" > gen.log 2> err.txt)
rc=$?
[ $rc -ne 0 ] && grep -q 'np' "$w/f/err.txt" && pass "legacy_f refuses the million-particle deck: $(head -1 "$w/f/err.txt")" ||
  fail "legacy_f does not refuse the million-particle deck (status $rc)"
start=$(date +%s)
if ! "$BIN/msph" run "$w/million.txt" -o "$w/run" --quiet > "$w/log" 2>&1; then
  fail "msph run of the million-particle deck: $(tail -1 "$w/log")"; exit 0
fi
np=$(awk 'NR==26 {print $1}' "$w/run/INDAT")
rows=$(wc -l < "$w/run/EPART")
finite=$(awk '{for (k = 1; k <= 7; k++) if ($k ~ /[Nn]a[Nn]|Inf/) bad++} END {print bad + 0}' "$w/run/EPART")
if [ "$np" -gt 1000000 ] && [ "$rows" = "$np" ] && [ "$finite" = 0 ]; then
  pass "msph runs $np particles ($(( $(date +%s) - start )) s, EPART $rows rows, all finite)"
else
  fail "million-particle run: np=$np, EPART rows=$rows, non-finite values=$finite"
fi
