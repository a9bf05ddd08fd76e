#!/usr/bin/env bash
# legacy_f generator: floating bodies and the sliding wedge (issue 13,
# generator part; spec deck-format.md 4.5, 4.6, 5; particle-generation.md
# 4, 5, 6.2; file-formats.md 2.6, 2.7, 2.9).
#  1. byte identity of every generator file of the body and wedge
#     reference folders (check_ref_folder.sh, GEN_ONLY=1);
#  2. the refusals: body types 3 and 4 (G21, G22: the legacy stops after
#     writing the small side files; here non-zero, the deck line named,
#     no file), another type, a 41st body, a wedge with a wavemaker;
#     type 2 (Antifer: G17, G19) generates every byte of the legacy but
#     its inertia (an open question, docs/fidelity.md issue 13);
#  3. the rigid-body velocities of the body particles follow the
#     generator's anticlockwise Omega (u = U - Omega (z - Z_c),
#     w = W + Omega (x - X_c)), the clockwise reading does not, and a
#     note: line names the opposite solver convention (floating-bodies.md
#     10 item 2);
#  4. Benchmark_4_initialPositions.dat holds exactly the wedge particles
#     nbf+1..nbfm of IPART, and Tsunami_Landslide.txt tan(beta).
set -u
. "$(dirname "$0")/tools/common.sh"
if [ ! -d "$REF" ]; then skip "generator bodies: $REF not found"; exit 0; fi
GEN=$BIN/SPHYSICSgen_2D
[ -x "$GEN" ] || { fail "generator bodies: $GEN missing (run make)"; exit 1; }
TMP=$(tmpdir) || exit 1
trap 'rm -rf "$TMP"' EXIT INT TERM

# ---- 1. byte identity
for f in generator/G18_three_squares_monaghan_angles \
         generator/G20_wedge_monaghan_dxW_double \
         generator/G23_two_squares_dalrymple_correctp_double \
         generator/G24_beach_wedge_and_square_body \
         W5_box_floating_square_dalrymple \
         W5_box_floating_square_dalrymple/periodic_variant \
         W6_box_floating_two_bodies_monaghan \
         W6_box_floating_two_bodies_monaghan/contact_variant \
         W6_box_floating_two_bodies_monaghan/double_variant \
         W6_box_floating_two_bodies_monaghan/riemann_conservative_variant \
         W7_wedge_beach_dalrymple; do
  out=$(GEN=$GEN GEN_ONLY=1 "$REPO/tests/tools/check_ref_folder.sh" "$REF/$f" 2>&1)
  case $out in
    "PASS "*"generator files identical"*) pass "bodies ${f#generator/}: generator files identical" ;;
    *) fail "bodies ${f#generator/}: $out" ;;
  esac
done
# ---- 2. refusals: non-zero, the deck line and item named, no file
# refuse NAME LINE ITEM [TEXT]: $TMP/deck.txt must be refused so
refuse() {
  local name=$1 line=$2 item=$3 text=${4:-} run=$TMP/bad_$1 rc msg
  mkdir -p "$run"
  (cd "$run" && "$GEN" < "$TMP/deck.txt" > "$TMP/out.txt" 2> "$TMP/err.txt"); rc=$?
  msg=$(cat "$TMP/err.txt")
  if [ $rc -eq 0 ]; then fail "bodies refusal $name: exit status 0"
  elif [[ $msg != *"SPHYSICSgen_2D: <stdin> line $line: $item"* ]]; then fail "bodies refusal $name: message does not name line $line / '$item': $msg"
  elif [ -n "$text" ] && [[ $msg != *"$text"* ]]; then fail "bodies refusal $name: no '$text' in: $msg"
  elif [ -n "$(ls "$run")" ]; then fail "bodies refusal $name: wrote $(ls "$run" | tr '\n' ' ')"
  else pass "bodies refusal $name -> $msg"; fi
}
cp "$REF/generator/G21_body_type3_stops/deck.txt" "$TMP/deck.txt"
refuse G21_body_type3 25 "floating body type" "body type 3 (tetrapod): not coded in SPHysics"
cp "$REF/generator/G22_body_type4_stops/deck.txt" "$TMP/deck.txt"
refuse G22_body_type4 25 "floating body type" "body type 4 (a new shape): not coded in SPHysics"
W5=$REF/W5_box_floating_square_dalrymple/deck.txt
awk 'NR==26 { sub(/^[^ \t]*/, "7") } { print }' "$W5" > "$TMP/deck.txt"
refuse body_type_7 26 "floating body type" "is not a legacy option"
# 41 bodies: the W5 body (lines 26-33) 41 times, "another" = 1 in between;
# the answer that asks for the 41st body is line 34 + 9*39 = 385
awk 'NR==34 { for (k = 1; k <= 40; k++) { print "1   another floating body";
              for (j = 26; j <= 33; j++) print b[j] } print "0"; next }
     NR >= 26 && NR <= 33 { b[NR] = $0 } { print }' "$W5" > "$TMP/deck.txt"
refuse forty_one_bodies 385 "add another floating body" "more than 40 floating bodies"
# a wedge with a wavemaker: the W7 deck with the wavemaker announced (line
# 22) and a piston after the obstacle answer (10 lines): the wedge answer
# moves from line 25 to 35
W7=$REF/W7_wedge_beach_dalrymple/deck.txt
awk 'NR==22 { sub(/^[^ \t]*/, "1") }
     { print }
     NR==23 { print "1  paddle type"; print "0.1  paddle centre"; print "0.0,0.8  Z range";
              print "0.0  twavemaker"; print "1  Nfreq"; print "0.05  A"; print "1.0  T";
              print "0.0  phase"; print "0.0  t_w"; print "0  another wavemaker" }' "$W7" > "$TMP/deck.txt"
refuse wedge_with_wavemaker 35 "add sliding wedge" "together with a wavemaker"
# type 2 (Antifer) generates: every file as the legacy's but line 5 of
# Floating_Bodies.txt (the moment of inertia), with its note: line
for f in G17_antifer_dalrymple_bcc_rotated G19_antifer_monaghan_bcc_correctp; do
  w=$TMP/antifer_$f; mkdir -p "$w"
  (cd "$w" && "$GEN" < "$REF/generator/$f/deck.txt" > gen.log 2>&1)
  bad=$(cmp_files "$REF/generator/$f" "$w" ${GEN_FILES/Floating_Bodies.txt/})
  cmp -s <(sed 5d "$REF/generator/$f/Floating_Bodies.txt") <(sed 5d "$w/Floating_Bodies.txt") || bad="$bad Floating_Bodies.txt(but line 5)"
  cmp -s <(sed -n 5p "$REF/generator/$f/Floating_Bodies.txt") <(sed -n 5p "$w/Floating_Bodies.txt") && bad="$bad line-5-no-longer-differs"
  grep -q "note: floating body 1 (Antifer): its moment of inertia I = " "$w/gen.log" || bad="$bad no-note"
  [ -z "$bad" ] && pass "bodies ${f%%_*} Antifer: every file as the legacy's but I (line 5 of Floating_Bodies.txt), with its note" ||
    fail "bodies ${f%%_*} Antifer:$bad"
done

# ---- 3. anticlockwise body velocities and the Omega note (G18: body 2
# has Omega = -1.5, U, W = 0.2, 0.1, angle -30)
w=$TMP/G18v; mkdir -p "$w"
(cd "$w" && "$GEN" < "$REF/generator/G18_three_squares_monaghan_angles/deck.txt" > gen.log 2>&1)
res=$(awk 'FNR == NR { l[NR] = $0; n = NR; next }
  FNR == 1 {
    nbfm = l[2] + 0; i = 3; first = nbfm + 1
    while (i + 9 <= n) {
      split(l[i+7], c); split(l[i+8], v); last = l[i+9] + 0
      for (p = first; p <= last; p++) { xc[p] = c[1]; zc[p] = c[2]; U[p] = v[1]; W[p] = v[2]; O[p] = v[3] }
      first = last + 1; i += 10
    }
    nb = last
  }
  FNR <= nb && FNR > nbfm {
    x = substr($0, 1, 16) + 0; z = substr($0, 17, 16) + 0
    u = substr($0, 33, 16) + 0; ww = substr($0, 49, 16) + 0
    ea = u - (U[FNR] - O[FNR]*(z - zc[FNR])); eb = ww - (W[FNR] + O[FNR]*(x - xc[FNR]))
    fa = u - (U[FNR] + O[FNR]*(z - zc[FNR])); fb = ww - (W[FNR] - O[FNR]*(x - xc[FNR]))
    ea = ea < 0 ? -ea : ea; eb = eb < 0 ? -eb : eb; fa = fa < 0 ? -fa : fa; fb = fb < 0 ? -fb : fb
    if (ea > e) e = ea; if (eb > e) e = eb; if (fa > f) f = fa; if (fb > f) f = fb; m++
  }
  END { printf "%d %.3g %.3g\n", m, e, f }' "$w/Floating_Bodies.txt" "$w/IPART")
read -r m e f <<< "$res"
if [ "${m:-0}" -gt 0 ] && awk -v e="$e" -v f="$f" 'BEGIN { exit !(e < 2e-6 && f > 1e-2) }'; then
  pass "bodies G18: $m body particles carry u = U - Omega (z - Z_c), w = W + Omega (x - X_c) (largest error $e; the clockwise reading is $f off)"
else
  fail "bodies G18: body velocities: $m particles, anticlockwise error $e, clockwise error $f"
fi
if grep -q 'note: floating body 2: Omega = -1.5.*floating-bodies.md 10 item 2' "$w/gen.log"; then
  pass "bodies G18: note line on the opposite Omega conventions"
else fail "bodies G18: no Omega note: $(grep note: "$w/gen.log" | head -3)"; fi
# no Omega note when every Omega is 0 (W5)
w=$TMP/W5n; mkdir -p "$w"
(cd "$w" && "$GEN" < "$W5" > gen.log 2>&1)
if grep -q 'note: floating body.*Omega' "$w/gen.log"; then fail "bodies W5: an Omega note although Omega = 0"
else pass "bodies W5: no Omega note (Omega = 0)"; fi

# ---- 4. the wedge files (W7, Dalrymple: 80 particles with companions)
w=$TMP/W7w; mkdir -p "$w"
(cd "$w" && "$GEN" < "$W7" > gen.log 2>&1)
nbf=$(sed -n 28p "$w/INDAT" | tr -d ' '); nbfm=$(sed -n 2p "$w/Floating_Bodies.txt" | tr -d ' ')
want=$(awk -v a="$nbf" -v b="$nbfm" 'NR > a && NR <= b { printf "%.9e %.9e\n", substr($0, 1, 16), substr($0, 17, 16) }' "$w/IPART")
got=$(awk '{ printf "%.9e %.9e\n", $1, $2 }' "$w/Benchmark_4_initialPositions.dat")
if [ -n "$got" ] && [ "$got" = "$want" ]; then
  pass "bodies W7: Benchmark_4_initialPositions.dat = IPART rows $((nbf+1))..$nbfm (the wedge)"
else fail "bodies W7: Benchmark_4_initialPositions.dat is not IPART rows $((nbf+1))..$nbfm"; fi
tl=$(sed -n 2p "$w/Tsunami_Landslide.txt" | tr -d ' ')
if [ "$(sed -n 1p "$w/Tsunami_Landslide.txt" | tr -d ' ')" = 1 ] &&
   awk -v t="$tl" 'BEGIN { exit !(t > 0.46630 && t < 0.46631) }'; then
  pass "bodies W7: Tsunami_Landslide.txt holds the flag 1 and tan(25 deg) = $tl"
else fail "bodies W7: Tsunami_Landslide.txt: $(tr '\n' ' ' < "$w/Tsunami_Landslide.txt")"; fi
exit $FAILED
