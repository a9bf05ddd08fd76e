#!/usr/bin/env bash
# msph solve with floating bodies and the sliding wedge (spec
# floating-bodies.md), beyond the byte identity of the reference runs
# (tests/tools/check_ref_solver.sh on W5, W6, W7 and their variants):
#  - W7 and W5 run byte-identical from the stored generator files;
#  - a wedge run without Benchmark_4_run30.txt is refused naming the file,
#    writes no output file and does not create the motion file; a motion
#    table of more than 1000 samples is refused;
#  - more than 21 bodies, a body range beyond nb, and a Riemann solver with
#    bodies are refused before any output (the file and line named);
#  - the legacy-defect note: lines appear for W5, W6, W7 (each run's own
#    items) and no floating-body note for a BOX deck without bodies;
#  - the dumps of steps 1, 2 of W5 and W6 (body-particle rates included)
#    equal the reference dumps;
#  - Verlet with bodies: the note line, the body particles' x, z in every
#    PART and EPART equal IPART, the centre in Floating_Bodies.RESTART is
#    the initial one (floating-bodies.md 8).
set -u
. "$(dirname "$0")/tools/common.sh"
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
REF=${SPHYSICS_REF:-$REPO/../shared/sphysics-ref}
MSPH="$BIN/msph"
[ -x "$MSPH" ] || { fail "floating bodies: $MSPH not built"; exit 1; }
if [ ! -d "$REF/W5_box_floating_square_dalrymple" ]; then
  skip "floating bodies: no reference folders at $REF"; exit 0
fi
W5=$REF/W5_box_floating_square_dalrymple
W6=$REF/W6_box_floating_two_bodies_monaghan
W7=$REF/W7_wedge_beach_dalrymple

for f in W7_wedge_beach_dalrymple W5_box_floating_square_dalrymple; do
  SOLVE="$MSPH solve" bash "$REPO/tests/tools/check_ref_solver.sh" "$REF/$f"
done | tee "$w/ref.txt"
grep -q '^FAIL' "$w/ref.txt" && FAILED=1

# setup FOLDER REFDIR: the stored generator files (and the wedge table)
setup() {
  local d=$1 r=$2; mkdir -p "$d"
  for f in $GEN_FILES Benchmark_4_run30.txt; do [ -f "$r/$f" ] && cp "$r/$f" "$d/$f"; done
  chmod -R u+w "$d"
  printf '%12d   XZ kind\n' 4 > "$d/precision_kind.2D"
}
# the INDAT line N set to V
indat() { sed -i "$2s/.*/  $3/" "$1/INDAT"; }
# refused NAME FOLDER REGEX: msph solve fails, its message matches, no output
refused() {
  local name=$1 d=$2 re=$3
  (cd "$d" && "$MSPH" solve > out.txt 2> err.txt); local rc=$?
  local msg; msg=$(head -1 "$d/err.txt")
  local out; out=$(cd "$d" && ls PART_* EPART DT ENERGY Floating_Bodies.RESTART MovingBodyHistory.out 2> /dev/null | tr '\n' ' ')
  if [ $rc -eq 0 ]; then fail "$name: exit status 0"
  elif ! grep -qE "$re" "$d/err.txt"; then fail "$name: message '$msg' does not match '$re'"
  elif [ -n "$out" ]; then fail "$name: output files written: $out"
  else pass "$name: $msg"; fi
}
# short FOLDER: tmax 0.01 s, a PART every 0.0025 s
short() { indat "$1" 31 0.01; indat "$1" 32 0.0025; }

# the wedge without its motion table
setup "$w/nowedge" "$W7"; rm "$w/nowedge/Benchmark_4_run30.txt"
refused "wedge without Benchmark_4_run30.txt" "$w/nowedge" '^msph: Benchmark_4_run30.txt: .*cannot open'
[ -e "$w/nowedge/Benchmark_4_run30.txt" ] && fail "wedge: the missing motion table was created" ||
  pass "wedge: the missing motion table is not created"
setup "$w/longwedge" "$W7"
{ echo 1001; for k in $(seq 0 1000); do echo "$k.0 0.0"; done; } > "$w/longwedge/Benchmark_4_run30.txt"
refused "wedge with 1001 samples" "$w/longwedge" '^msph: Benchmark_4_run30.txt line 1: number of samples: 1001: must lie in 1\.\.1000'

# 22 bodies of two particles each (W5's 344..389)
setup "$w/bodies22" "$W5"
awk 'NR <= 2' "$W5/Floating_Bodies.txt" > "$w/bodies22/Floating_Bodies.txt"
for k in $(seq 1 22); do
  awk -v k=$k -v n=$((343 + 2 * k)) 'NR == 3 {printf "%12d\n", k; next}
    NR == 12 {printf "%12d\n", n; next} NR > 3 && NR < 12' "$W5/Floating_Bodies.txt" >> "$w/bodies22/Floating_Bodies.txt"
done
refused "22 floating bodies" "$w/bodies22" '^msph: Floating_Bodies.txt line 213: body number: 22: at most 21 floating bodies'
setup "$w/range" "$W5"; sed -i '12s/.*/        2290/' "$w/range/Floating_Bodies.txt"
refused "a body beyond nb" "$w/range" '^msph: Floating_Bodies.txt line 12: last particle: 2290: body 1 must own particles 344\.\.n with n <= nb = 389'
setup "$w/riemann" "$W5"; indat "$w/riemann" 41 1
refused "a Riemann solver with bodies" "$w/riemann" '^msph: INDAT line 41: iRiemannSolver: 1'
setup "$w/riemann2" "$W5"; indat "$w/riemann2" 41 2
refused "Riemann option 2 with Dalrymple bodies" "$w/riemann2" '^msph: INDAT line 41: iRiemannSolver: 2: a Riemann solver needs repulsive \(Monaghan\) boundaries'
setup "$w/perimon" "$W6"; indat "$w/perimon" 6 1
refused "x-periodic bodies with repulsive boundaries" "$w/perimon" '^msph: INDAT line 6: i_periodicOBs\(1\): x-periodic floating bodies with repulsive boundaries are not supported'

# the note: lines of each run
notes() { # NAME FOLDER WANTED-ITEMS: the floating-body notes name exactly these items
  local name=$1 d=$2 want=$3
  (cd "$d" && "$MSPH" solve > out.txt 2> err.txt) || { fail "$name: solve failed: $(head -1 "$d/err.txt")"; return; }
  local got; got=$(grep -E '^note: (floating bodies|sliding wedge): ' "$d/out.txt" | sed 's/.* 10 item \([0-9a-z]*\))$/\1/' | sort -n | tr '\n' ' ')
  [ "$got" = "$want" ] && pass "$name: floating-body notes for items ${want:-none}" ||
    fail "$name: floating-body notes for items [$got], want [$want]"
}
setup "$w/n5" "$W5"; short "$w/n5"; notes "W5 notes" "$w/n5" "1 3 10 12 "
setup "$w/n6" "$W6"; short "$w/n6"; notes "W6 notes" "$w/n6" "1 2 4 5 6 7 10 12 "
setup "$w/n7" "$W7"; short "$w/n7"; notes "W7 notes" "$w/n7" "9 "
mkdir -p "$w/box" && (cd "$w/box" && "$MSPH" gen "$REPO/inputs/short/s01_gaussian_pc_artificial.txt" > /dev/null 2>&1)
indat "$w/box" 31 0.002
notes "BOX deck without bodies" "$w/box" ""

# the debugging dumps of steps 1 and 2 (state, fluid and body-particle
# rates of the first force evaluation) equal the reference's dumps
for r in "$W5" "$W6"; do
  n=${r##*/}; setup "$w/d_$n" "$r"; short "$w/d_$n"
  (cd "$w/d_$n" && MSPH_DUMP_STEPS=1,2 "$MSPH" solve > /dev/null 2>&1)
  for st in 0001 0002; do
    if cmp -s <(grep -v '^#' "$w/d_$n/dump_step$st.txt" 2> /dev/null) <(grep -v '^#' "$r/dumps/dump_step$st.txt"); then
      pass "$n: dump_step$st.txt equals the reference dump"
    else fail "$n: dump_step$st.txt differs from the reference dump"; fi
  done
done

# Verlet with bodies: frozen
setup "$w/verlet" "$W5"; short "$w/verlet"; indat "$w/verlet" 2 2; indat "$w/verlet" 45 40
notes "W5 with Verlet notes" "$w/verlet" "3 8 12 "
bad=""
for f in $(cd "$w/verlet" && ls PART_* EPART 2> /dev/null); do
  cmp -s <(sed -n '344,389p' "$w/verlet/IPART" | cut -c1-32) <(sed -n '344,389p' "$w/verlet/$f" | cut -c1-32) || bad="$bad $f"
done
n=$(cd "$w/verlet" && ls PART_* 2> /dev/null | wc -l)
[ "$n" -gt 0 ] && [ -z "$bad" ] && pass "Verlet: body particle x, z in $n PART files and EPART equal IPART" ||
  fail "Verlet: body particles moved in:${bad:- (no PART files)}"
[ "$(sed -n 10p "$w/verlet/Floating_Bodies.RESTART")" = "$(sed -n 10p "$W5/Floating_Bodies.txt")" ] &&
  pass "Verlet: the centre in Floating_Bodies.RESTART is the initial one" ||
  fail "Verlet: centre $(sed -n 10p "$w/verlet/Floating_Bodies.RESTART"), want $(sed -n 10p "$W5/Floating_Bodies.txt")"
exit $FAILED
