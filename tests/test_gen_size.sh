#!/usr/bin/env bash
# msph gen counts the particles a deck asks for before it makes them
# (issue 17 item 8).  Before, a deck asking for 2.9e7 particles wrote
# 2.5 GB of IPART before anything said how big it was, and one asking for
# 1.5e9 ran two minutes to an out-of-memory message.  Now each fill adds
# an upper bound of its particles first; from a million on, the estimate
# is printed with its memory and IPART size, and what the machine cannot
# hold is refused at once, naming the deck line, with no file written.
# Decks: inputs/dambreak.txt with the spacing (line 18) 1e-4 m (3.9e8
# particles) and 1.5e-3 m (1.75e6 particles, with MSPH_GEN_MEM_MB=50: the
# memory taken as available, the test's hook).
set -u
. "$(dirname "$0")/tools/common.sh"
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
spacing() { sed "18s/.*/$1,$1\t\t\tSpacing dx,dz?/" "$REPO/inputs/dambreak.txt" > "$2"; }
mkdir -p "$w/big" "$w/mid" "$w/small"
spacing 0.0001 "$w/big/deck.txt"
spacing 0.0015 "$w/mid/deck.txt"
start=$(date +%s)
(cd "$w/big" && timeout 60 "$BIN/msph" gen deck.txt > out.log 2>&1); rc=$?
secs=$(( $(date +%s) - start ))
if [ $rc != 0 ] && [ $rc != 124 ] && grep -q 'deck.txt line 29: fill region 1: about 3.88e+08 particles need about [0-9]* MB while generating, more than the [0-9]* MB this machine has available' "$w/big/out.log"; then
  pass "gen_size: 3.9e8 particles refused in ${secs} s, naming deck line 29 and the memory"
else
  fail "gen_size: 3.9e8 particles (status $rc, $secs s): $(tail -1 "$w/big/out.log")"
fi
[ "$secs" -le 10 ] && pass "gen_size: the refusal comes before any particle is made (${secs} s)" || fail "gen_size: the refusal took $secs s"
ls "$w/big" | grep -q -e INDAT -e IPART && fail "gen_size: files written before the refusal" || pass "gen_size: no file written (3.9e8)"
(cd "$w/mid" && MSPH_GEN_MEM_MB=50 timeout 60 "$BIN/msph" gen deck.txt > out.log 2>&1); rc=$?
if grep -q '^msph gen: fill region 1: at most about 1.7[0-9]e+06 particles up to here: about 2[0-9][0-9] MB of memory while generating, 18[0-9] MB of IPART' "$w/mid/out.log" &&
   [ $rc != 0 ] && grep -q 'more than the 50 MB this machine has available' "$w/mid/out.log"; then
  pass "gen_size: 1.75e6 particles announced with memory and IPART size, refused over 50 MB (status $rc)"
else
  fail "gen_size: 1.75e6 particles with 50 MB (status $rc): $(grep -m1 'at most' "$w/mid/out.log") $(tail -1 "$w/mid/out.log")"
fi
ls "$w/mid" | grep -q -e INDAT -e IPART && fail "gen_size: files written before the refusal (1.75e6)" || pass "gen_size: no file written (1.75e6)"
# a deck below a million particles says nothing more than before
(cd "$w/small" && "$BIN/msph" gen "$REPO/inputs/dambreak.txt" > out.log 2>&1) && ! grep -q 'at most about' "$w/small/out.log" &&
  pass "gen_size: the default dam break prints no estimate" || fail "gen_size: the default dam break: $(grep -m1 'at most' "$w/small/out.log")"
exit $FAILED
