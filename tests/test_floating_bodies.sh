#!/usr/bin/env bash
# Floating bodies and the sliding wedge, legacy_f's solver (issue 13;
# spec floating-bodies.md).  1. The reference folders with bodies or the
# wedge (W5 and its periodic and restart variants, W6 and its contact and
# double-XZ variants, W7): every stored solver file byte-identical, and
# the solver log holds the note: lines of the legacy defects
# (floating-bodies.md 10) each run exercises; a BOX run without bodies
# (V1) prints none of them.  2. Refusals before any output file: a wedge
# run without Benchmark_4_run30.txt (the file is named and not created),
# 22 bodies, a body numbered out of order.  3. Verlet with bodies
# (floating-bodies.md 8): the body particles never move (x, z, u, w of
# every PART and EPART equal IPART's), the centre stays in
# Floating_Bodies.RESTART, and the note: line of item 8 is printed.
set -u
. "$(dirname "$0")/tools/common.sh"
if [ ! -d "$REF" ]; then skip "floating bodies: $REF not found"; exit 0; fi
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
S="$BIN/SPHYSICS_2D"

# ---- 1. the references, with their note: lines ----
# folder:items of floating-bodies.md 10 whose note: lines the log must hold
for fi in W7_wedge_beach_dalrymple:9 \
          W5_box_floating_square_dalrymple:1,3,10,12 \
          W5_box_floating_square_dalrymple/periodic_variant:1,2,3,10,12 \
          W5_box_floating_square_dalrymple/restart_variant:3,10,12,13a \
          W6_box_floating_two_bodies_monaghan:1,2,4,5,6,7,10,12 \
          W6_box_floating_two_bodies_monaghan/contact_variant:1,4,5,6,7,10,12 \
          W6_box_floating_two_bodies_monaghan/double_variant:1,2,4,5,6,7,10,12 \
          V1_dambreak_wendland_mls:none; do
  fo=${fi%%:*}; items=${fi#*:}; r=$REF/$fo
  if [ ! -d "$r" ]; then skip "$fo: not in $REF"; continue; fi
  out=$(KEEP=1 TMPDIR=$w "$REPO/tests/tools/check_ref_solver.sh" "$r" "floating bodies $fo")
  echo "$out" | grep -E '^(PASS|FAIL)'
  echo "$out" | grep -q '^FAIL' && FAILED=1
  d=$(echo "$out" | sed -n 's/^run folder: //p')
  log="$d/solve.log"
  if [ "$items" = none ]; then
    n=$(grep -cE '^note: (floating bodies|sliding wedge):' "$log")
    [ "$n" = 0 ] && pass "floating bodies $fo: no floating-body or wedge note: line" ||
      fail "floating bodies $fo: $n floating-body or wedge note: lines in a run without them"
  else
    missing=""
    for it in ${items//,/ }; do
      grep -qE "^note: (floating bodies|sliding wedge): .*floating-bodies.md .*10 item $it\)" "$log" || missing="$missing $it"
    done
    [ -z "$missing" ] && pass "floating bodies $fo: note: lines of floating-bodies.md 10 items $items" ||
      fail "floating bodies $fo: no note: line for floating-bodies.md 10 item(s)$missing"
    # items the run does not exercise must not be claimed
    extra=""
    for it in 1 2 3 4 5 6 7 8 9 10 12 13a; do
      case ",$items," in *",$it,"*) continue ;; esac
      grep -qE "^note: .*10 item $it\)" "$log" && extra="$extra $it"
    done
    [ -z "$extra" ] && pass "floating bodies $fo: no note: line of an item it does not exercise" ||
      fail "floating bodies $fo: note: lines of items it does not exercise:$extra"
  fi
  rm -rf "$d"
done

# base DIR REFDIR: the solver inputs of a reference folder in DIR
base() {
  local d=$1 r=$2 f
  mkdir -p "$d"
  for f in INDAT IPART gate wavemaker Tsunami_Landslide.txt Floating_Bodies.txt NORMALS.init matlabin; do
    [ -e "$r/$f" ] && cp "$r/$f" "$d/"
  done
  chmod -R u+w "$d"
}
# refused NAME DIR REGEX: the solver in DIR stops with a message matching
# REGEX and writes no output file
refused() {
  local name=$1 d=$2 want=$3
  (cd "$d" && "$S" > out.txt 2> err.txt); local rc=$?
  local msg; msg=$(head -1 "$d/err.txt")
  if [ $rc -eq 0 ]; then fail "$name: exit status 0"; return; fi
  if ! grep -qE "^SPHYSICS_2D: $want" "$d/err.txt"; then fail "$name: message '$msg' does not match '$want'"; return; fi
  local outs; outs=$(cd "$d" && ls $SOLVER_FILES_GLOB 2>/dev/null | tr '\n' ' ')
  if [ -n "$outs" ]; then fail "$name: output written before the refusal: $outs"; return; fi
  pass "$name: $msg"
}

# ---- 2. refusals ----
r7=$REF/W7_wedge_beach_dalrymple
if [ -d "$r7" ]; then
  d=$w/nowedge; base "$d" "$r7"; rm -f "$d/Benchmark_4_run30.txt"
  refused "wedge without its motion table" "$d" 'Benchmark_4_run30.txt: cannot open'
  [ -e "$d/Benchmark_4_run30.txt" ] && fail "wedge without its motion table: Benchmark_4_run30.txt was created" ||
    pass "wedge without its motion table: Benchmark_4_run30.txt not created"
  # a table that ends at t = 0.01 in a run to 0.03: the wedge stops
  # where the table ends but keeps its last velocities (10 item 9)
  d=$w/shortwedge; base "$d" "$r7"; printf '3\n0.000 0.000\n0.005 0.005\n0.010 0.020\n' > "$d/Benchmark_4_run30.txt"
  sed -i '31s/.*/  3.00000012E-02/' "$d/INDAT"
  if (cd "$d" && "$S" > solve.log 2>&1); then
    wx() { sed -n 441,520p "$d/$1" | cut -c1-${2:-64}; }
    moved=$(cmp -s <(wx IPART 32) <(wx EPART 32) || echo yes)
    still=$(cmp -s <(wx PART_0002) <(wx EPART) && echo yes)
    nzero=$(sed -n 441,520p "$d/EPART" | awk '$3 == 0 || $3 == "-0.00000000E+00" {n++} END {print n+0}')
    [ "$moved" = yes ] && [ "$still" = yes ] && [ "$nzero" = 0 ] &&
      pass "wedge after its table: moved, then still from PART_0002 to EPART with its last u (80 particles)" ||
      fail "wedge after its table: moved '$moved', still '$still', particles with u = 0: $nzero"
  else
    fail "wedge after its table: solver failed: $(tail -1 "$d/solve.log")"
  fi
  d=$w/bigwedge; base "$d" "$r7"; { echo 1001; seq 1 1001 | awk '{print $1*0.001, $1*0.01}'; } > "$d/Benchmark_4_run30.txt"
  refused "wedge table of 1001 samples" "$d" 'Benchmark_4_run30.txt line 1: number of samples: must lie in 1..1000'
fi
r5=$REF/W5_box_floating_square_dalrymple
if [ -d "$r5" ]; then
  # 22 bodies of two particles each (344..387)
  d=$w/22bodies; base "$d" "$r5"
  { head -2 "$r5/Floating_Bodies.txt"
    for k in $(seq 1 22); do
      echo "           $k"; sed -n 4,11p "$r5/Floating_Bodies.txt"; echo "         $((343 + 2*k))"
    done; } > "$d/Floating_Bodies.txt"
  refused "22 floating bodies" "$d" 'Floating_Bodies.txt line 213: body number: more than 21 floating bodies'
  d=$w/badnumber; base "$d" "$r5"; sed -i '3s/.*/           2/' "$d/Floating_Bodies.txt"
  refused "body numbered 2 first" "$d" 'Floating_Bodies.txt line 3: body number: must be 1'
  d=$w/badrange; base "$d" "$r5"; sed -i '12s/.*/        2280/' "$d/Floating_Bodies.txt"
  refused "body beyond nb" "$d" 'Floating_Bodies.txt line 12: last particle of the body: '
  # a Riemann solver with Dalrymple boundaries (issue 14): refused, bodies
  # or not (the legacy silently never calls it)
  d=$w/riemann2; base "$d" "$r5"; sed -i '41s/.*/           2/' "$d/INDAT"
  refused "Riemann option 2 with Dalrymple bodies" "$d" 'INDAT line 41: iRiemannSolver: 2: a Riemann solver needs repulsive \(Monaghan\) boundaries'
fi
r6=$REF/W6_box_floating_two_bodies_monaghan
if [ -d "$r6" ]; then
  # x-periodic bodies with repulsive boundaries: their wrapped normals
  # (floating-bodies.md 5 step 13) are not described exactly
  d=$w/perimon; base "$d" "$r6"; sed -i '6s/.*/           1/' "$d/INDAT"
  refused "x-periodic bodies with repulsive boundaries" "$d" 'INDAT line 6: i_periodicOBs\(1\): x-periodic floating bodies with repulsive boundaries are not supported'
fi
if [ -d "$r5" ]; then

  # ---- 3. Verlet: frozen bodies ----
  d=$w/verlet; base "$d" "$r5"
  sed -i -e '2s/.*/           2/' -e '31s/.*/  3.00000012E-02/' -e '45s/.*/          40/' -e '47s/.*/           1/' "$d/INDAT"
  if (cd "$d" && "$S" > solve.log 2>&1); then
    grep -qE '^note: floating bodies: .*10 item 8\)' "$d/solve.log" && pass "Verlet with bodies: note: line of floating-bodies.md 10 item 8" ||
      fail "Verlet with bodies: no note: line of item 8"
    nb_=$(cd "$d" && ls PART_* EPART | wc -l); moved=""
    for f in $(cd "$d" && ls PART_* EPART); do
      cmp -s <(sed -n 344,389p "$d/IPART" | cut -c1-64) <(sed -n 344,389p "$d/$f" | cut -c1-64) || moved="$moved $f"
    done
    [ "$nb_" -ge 3 ] && [ -z "$moved" ] && pass "Verlet with bodies: body particle x, z, u, w of $nb_ snapshots equal IPART" ||
      fail "Verlet with bodies: body particles moved in$moved ($nb_ snapshots)"
    [ "$(sed -n 10p "$d/Floating_Bodies.RESTART")" = "  0.762000024      0.483999997    " ] &&
      pass "Verlet with bodies: the centre in Floating_Bodies.RESTART stays at its initial value" ||
      fail "Verlet with bodies: centre in Floating_Bodies.RESTART is '$(sed -n 10p "$d/Floating_Bodies.RESTART")'"
    # the fluid does move (the run is not frozen as a whole)
    cmp -s <(sed -n 390,2279p "$d/IPART") <(sed -n 390,2279p "$d/EPART") && fail "Verlet with bodies: the fluid did not move" ||
      pass "Verlet with bodies: the fluid moves"
  else
    fail "Verlet with bodies: solver failed: $(tail -1 "$d/solve.log")"
  fi
fi
exit $FAILED
