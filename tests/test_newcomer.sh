#!/usr/bin/env bash
# The newcomer's path (README "Quick start"): a fresh clone of the
# committed repository, then `make run` first, before anything else has
# built or made a folder in it.  Only what git holds travels: the clone has
# no build/ and no out/.  The run's files must be complete: the same bytes
# as the stored legacy_f answer file of that deck (compare/reference, made
# by `make reference` from legacy_f, which matches the real SPHysics).
# Then the README's other forms: RUN_DIR with missing parents, a failed
# run that leaves the older run in place.  make run builds msph alone; the
# comparisons use the msph-compare of the tree under test ($BIN).
set -u
. "$(dirname "$0")/tools/common.sh"
w=$(tmpdir); trap 'chmod -R u+w "$w" 2>/dev/null; rm -rf "$w"' EXIT
name=s01_gaussian_pc_artificial
deck=inputs/short/$name.txt
if ! git -C "$REPO" rev-parse HEAD >/dev/null 2>&1; then
  skip "newcomer: $REPO is not a git repository"; exit 0
fi
git clone -q "$REPO" "$w/p" 2> "$w/clone.err" || { fail "newcomer: git clone: $(head -1 "$w/clone.err")"; exit 1; }
cd "$w/p"
[ ! -e build ] && [ ! -e out ] && pass "newcomer: the clone has no build/ and no out/" || fail "newcomer: the clone already has build/ or out/"
# a make of our own, not the jobserver of the make test that runs us
unset MAKEFLAGS MFLAGS MAKELEVEL MAKEOVERRIDES
if make -j2 run DECK=$deck > "$w/run.log" 2>&1; then
  pass "newcomer: make run DECK=$deck on a fresh clone"
else
  fail "newcomer: make run DECK=$deck on a fresh clone: $(grep -v '^\(gcc\|gfortran\|ld\|objcopy\|nm\|rm\) ' "$w/run.log" | tail -3 | tr '\n' ' ')"
  exit 1
fi
grep -q "^Done in .* in out/$name " "$w/run.log" && pass "newcomer: make run says where the outputs are" || fail "newcomer: make run does not say where the outputs are: $(tail -1 "$w/run.log")"
o=out/$name
ref=compare/reference/$name.h5
if "$BIN/msph-compare" "$ref" "$o" > "$w/cmp.log" 2>&1; then
  pass "newcomer: out/$name holds the legacy_f answer file's bytes"
else
  fail "newcomer: out/$name differs from $ref: $(grep -v '^agree' "$w/cmp.log" | tail -2 | tr '\n' ' ')"
fi
nref=$("$BIN/msph-compare" --list "$ref" | sed -n 's/.*: \([0-9]*\) files.*/\1/p')
nout=$(ls "$o" | grep -vc '\.log$')
[ "$nref" -gt 0 ] && [ "$nout" = "$nref" ] && pass "newcomer: all $nref files, no more, no fewer" || fail "newcomer: $nout files in $o, the answer file has $nref"
[ -s "$o/msph.log" ] && grep -q "are in out/$name\$" "$o/msph.log" && pass "newcomer: the log is in the run folder and names it" || fail "newcomer: $o/msph.log missing or names another folder"
ls -a out | grep -q partial && fail "newcomer: a staging folder was left in out/" || pass "newcomer: no staging folder left"
# RUN_DIR whose parents do not exist
if make run DECK=$deck RUN_DIR=deep/a/b > "$w/run2.log" 2>&1 && "$BIN/msph-compare" "$ref" deep/a/b > /dev/null 2>&1; then
  pass "newcomer: make run RUN_DIR=deep/a/b creates the parents"
else
  fail "newcomer: make run RUN_DIR=deep/a/b: $(tail -2 "$w/run2.log" | tr '\n' ' ')"
fi
# a failed run leaves the older run where it was
printf '0\n7\n' > "$w/bad.txt"
before=$(cd "$o" && cat PART_0001 RESTART | md5sum)
if make run DECK="$w/bad.txt" RUN_DIR=$o > "$w/run3.log" 2>&1; then
  fail "newcomer: make run on a bad deck succeeded"
else
  grep -q 'bad.txt line 2' "$w/run3.log" && pass "newcomer: make run on a bad deck names the deck line" || fail "newcomer: make run on a bad deck: $(tail -2 "$w/run3.log" | tr '\n' ' ')"
  [ "$(cd "$o" && cat PART_0001 RESTART 2>/dev/null | md5sum)" = "$before" ] && pass "newcomer: the older run survives a failed one" || fail "newcomer: a failed make run changed the older run"
fi
exit $FAILED
