#!/usr/bin/env bash
# Smoke versions of two thesis cases of make validate (issue 6,
# docs/validation.md), fast enough for make test; the same decks, the same
# measurements and the same tolerances as make validate:
#   - interface_profiles: inputs/thesis/interface_profiles/square_drop.txt as
#     it is (two steps): colour, |n| and curvature across a square drop's
#     interface against the continuum profiles (msph-validate profiles);
#   - dambreak: inputs/thesis/dambreak/dambreak.txt (SPHysics Case1) cut at
#     t = 0.4 s (T = t sqrt(2g/a) = 1.77 instead of 3.37): the surge front
#     against the Martin & Moyce points up to that time (msph-validate
#     dambreak), within the 10 % of the full case.
# One PASS/FAIL line per row, plus one per run.
set -u
. "$(dirname "$0")/tools/common.sh"
V=$BIN/msph-validate
for p in "$V" "$BIN/msph"; do
  [ -x "$p" ] || { fail "thesis_smoke: $p missing (run make)"; exit 1; }
done
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
data=$REPO/tests/validate/data

# run NAME DECK: msph run of DECK into $w/NAME
run() {
  if "$BIN/msph" run "$2" -o "$w/$1" --quiet > "$w/$1.log" 2>&1; then pass "thesis_smoke: msph run of $1"
  else fail "thesis_smoke: msph run of $1: $(tail -2 "$w/$1.log" | tr '\n' ' ')"; return 1; fi
}

if run square_drop "$REPO/inputs/thesis/interface_profiles/square_drop.txt"; then
  mkdir -p "$w/p"; vrows "$w" profiles profiles "$w/square_drop" "$w/p"
fi

# the dam break to t = 0.4 s: only the tmax answer changes
sed 's/^0\.76,0\.01\([[:space:]]\)/0.40,0.01\1/' "$REPO/inputs/thesis/dambreak/dambreak.txt" > "$w/dambreak.txt"
if ! grep -q '^0\.40,0\.01' "$w/dambreak.txt"; then
  fail "thesis_smoke: the tmax answer of inputs/thesis/dambreak/dambreak.txt is not '0.76,0.01'"
elif run dambreak "$w/dambreak.txt"; then
  mkdir -p "$w/d"; vrows "$w" dambreak dambreak "$w/dambreak" "$w/d" "$data/martin_moyce1952_n2_2.tsv"
fi
exit ${FAILED:-0}
