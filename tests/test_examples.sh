#!/usr/bin/env bash
# The seven decks that ship with SPHysics 2D v2.2 (../shared/sphysics-ref/
# examples) run unchanged (issue 13 item 4, issue 14 item 5), as the user
# brings them (Windows line endings, compiler answer 3, which we ignore:
# spec floating-bodies.md 9.1), with the input files the deck needs beside
# it (Case4's wedge table Benchmark_4_run30.txt, Case7's paddle motion
# FocusWavePaddle.dat).  For each: both generators write the same files
# from the unchanged deck; legacy_f's solver and msph solve, run for the
# first steps (INDAT's tmax cut: the full runs are seconds of simulated
# time), write the same bytes.  `msph run` on Case4 in its own folder (the
# motion table beside it) starts and writes its first PART file.  Case4
# without its motion table is refused by both solvers before any output,
# naming the file, and nothing named Benchmark_4_run30.txt is created.
# The generator-only references of the floating-body family (G17, G19,
# G20, G23, G24) run through both solvers for their first steps with the
# same bytes.
set -u
. "$(dirname "$0")/tools/common.sh"
EX=$REF/examples
if [ ! -d "$EX" ]; then skip "examples: $EX not found"; exit 0; fi
w=$(tmpdir); trap 'rm -rf "$w"' EXIT

# short_indat DIR TMAX: tmax (INDAT line 31) cut to TMAX, out (line 32)
# to half of it
short_indat() {
  awk -v t="$2" 'NR == 31 {print "  " t; next} NR == 32 {print "  " t / 2; next} {print}' "$1/INDAT" > "$1/INDAT.short" &&
    mv "$1/INDAT.short" "$1/INDAT"
}

for c in Case1 Case2 Case3 Case4 Case6 Case7 Case8; do
  d=$EX/$c
  for p in f c; do
    mkdir -p "$w/$c.$p"
    cp "$d"/* "$w/$c.$p/"; chmod -R u+w "$w/$c.$p"; rm -f "$w/$c.$p/deck.txt"
  done
  (cd "$w/$c.f" && "$BIN/SPHYSICSgen_2D" < "$d/deck.txt" > gen.log 2>&1) ||
    { fail "$c: legacy_f generator: $(grep -m1 'line' "$w/$c.f/gen.log")"; continue; }
  (cd "$w/$c.c" && "$BIN/msph" gen "$d/deck.txt" > gen.log 2>&1) ||
    { fail "$c: msph gen: $(tail -1 "$w/$c.c/gen.log")"; continue; }
  bad=$(cmp_files "$w/$c.f" "$w/$c.c" $GEN_FILES precision_kind.2D)
  if [ -n "$bad" ]; then fail "$c: the generators differ:$bad"; continue; fi
  pass "$c: both generators accept the unchanged deck, same files ($(awk 'NR == 26 {print $1}' "$w/$c.f/INDAT") particles)"
  for p in f c; do short_indat "$w/$c.$p" 0.002; done
  (cd "$w/$c.f" && "$BIN/SPHYSICS_2D" > solve.log 2>&1) ||
    { fail "$c: legacy_f solver: $(tail -1 "$w/$c.f/solve.log")"; continue; }
  (cd "$w/$c.c" && "$BIN/msph" solve --quiet > solve.log 2>&1) ||
    { fail "$c: msph solve: $(tail -1 "$w/$c.c/solve.log")"; continue; }
  files=$(cd "$w/$c.f" && ls $SOLVER_FILES_GLOB 2>/dev/null)
  bad=$(cmp_files "$w/$c.f" "$w/$c.c" $files)
  nparts=$(cd "$w/$c.f" && ls PART_* 2>/dev/null | wc -l)
  if [ -n "$bad" ]; then fail "$c: the solvers differ over the first steps:$bad"
  elif [ "$nparts" -lt 1 ] || [ ! -f "$w/$c.f/EPART" ]; then fail "$c: the short run wrote $nparts PART files"
  else pass "$c: legacy_f and msph solve write the same $(echo $files | wc -w) files over t = 0 .. 0.002 s ($(grep -c . "$w/$c.f/DT") DT lines)"; fi
done

# the generator-only references of the family (bodies of both types and
# boundary treatments, several bodies, the wedge in a Monaghan double-XZ
# beach and beside a body): both solvers, from legacy_f's generator
# files (and W7's motion table for a wedge), write the same bytes over
# t = 0 .. 0.01 s -- the cases no solver reference covers.  (G18 is left
# out: a generator test whose three Monaghan bodies blow the run up in
# its first steps, in both solvers alike -- the cell grid runs away.)
for g in G17_antifer_dalrymple_bcc_rotated G19_antifer_monaghan_bcc_correctp \
         G20_wedge_monaghan_dxW_double G23_two_squares_dalrymple_correctp_double G24_beach_wedge_and_square_body; do
  d=$REF/generator/$g; [ -d "$d" ] || continue
  mkdir -p "$w/$g.f"
  (cd "$w/$g.f" && "$BIN/SPHYSICSgen_2D" < "$d/deck.txt" > gen.log 2>&1) || { fail "$g: legacy_f generator failed"; continue; }
  [ "$(head -1 "$w/$g.f/Tsunami_Landslide.txt" | tr -d ' ')" = 1 ] && cp "$REF/W7_wedge_beach_dalrymple/Benchmark_4_run30.txt" "$w/$g.f/"
  short_indat "$w/$g.f" 0.01
  cp -r "$w/$g.f" "$w/$g.c"
  (cd "$w/$g.f" && "$BIN/SPHYSICS_2D" > solve.log 2>&1) || { fail "$g: legacy_f solver: $(tail -1 "$w/$g.f/solve.log")"; continue; }
  (cd "$w/$g.c" && "$BIN/msph" solve --quiet > solve.log 2>&1) || { fail "$g: msph solve: $(tail -1 "$w/$g.c/solve.log")"; continue; }
  files=$(cd "$w/$g.f" && ls $SOLVER_FILES_GLOB 2>/dev/null)
  bad=$(cmp_files "$w/$g.f" "$w/$g.c" $files)
  if [ -n "$bad" ]; then fail "$g: the solvers differ:$bad"
  else pass "$g: legacy_f and msph solve write the same $(echo $files | wc -w) files over t = 0 .. 0.01 s ($(grep -c . "$w/$g.f/DT") DT lines)"; fi
done

# msph run on the deck in its own folder: the motion table is taken from
# beside the deck
mkdir -p "$w/user4"; cp "$EX/Case4"/* "$w/user4/"; chmod -R u+w "$w/user4"
(cd "$w/user4" && "$BIN/msph" gen deck.txt > /dev/null 2>&1) || fail "Case4: msph gen in the deck's folder"
# (the full run is 3 s of simulated time: here only that msph run gets past
# the start-up with the motion table copied from beside the deck)
OUT=$(cd "$w/user4" && timeout 10 "$BIN/msph" run deck.txt -o run --quiet 2>&1); rc=$?
if [ -f "$w/user4/run/Benchmark_4_run30.txt" ] && [ -f "$w/user4/run/PART_0001" ] &&
   cmp -s "$w/user4/run/Benchmark_4_run30.txt" "$EX/Case4/Benchmark_4_run30.txt"; then
  pass "Case4: msph run copies the motion table from beside the deck and runs (PART_0001 written)"
else
  fail "Case4: msph run (rc $rc): $(echo "$OUT" | tail -2 | tr '\n' ' ')"
fi

# without the motion table: a clear refusal, no output, no empty file
for p in f c; do
  rm -f "$w/Case4.$p"/PART_* "$w/Case4.$p"/EPART "$w/Case4.$p"/DT "$w/Case4.$p"/ENERGY "$w/Case4.$p"/RESTART
  rm -f "$w/Case4.$p/Benchmark_4_run30.txt"
  if [ $p = f ]; then OUT=$(cd "$w/Case4.$p" && "$BIN/SPHYSICS_2D" 2>&1); rc=$?; prog=legacy_f
  else OUT=$(cd "$w/Case4.$p" && "$BIN/msph" solve --quiet 2>&1); rc=$?; prog=msph; fi
  wrote=$(cd "$w/Case4.$p" && ls PART_* EPART DT ENERGY Benchmark_4_run30.txt 2>/dev/null)
  if [ $rc -eq 0 ]; then fail "Case4 without its motion table: $prog ran (exit 0)"
  elif [ -n "$wrote" ]; then fail "Case4 without its motion table: $prog wrote $(echo $wrote)"
  elif ! grep -q 'Benchmark_4_run30.txt' <<< "$OUT"; then fail "Case4 without its motion table: $prog does not name the file: $(echo "$OUT" | tail -1)"
  else pass "Case4 without its motion table: $prog refuses, naming it, and writes nothing: $(grep -m1 'Benchmark_4_run30.txt' <<< "$OUT")"; fi
done
exit 0
