#!/usr/bin/env bash
# The C generator (msph gen) on floating bodies and the sliding wedge
# (issue 13; spec deck-format.md 3.1 B9, 3.2 C10-C11, 4.5, 4.6, 5;
# particle-generation.md 4, 6.2; file-formats.md 2.6, 2.7, 2.9):
#   - every generator file of the body and wedge reference folders is
#     byte-identical (tests/tools/check_ref_folder.sh with msph);
#   - Antifer bodies (G17, G19) are generated, every byte the legacy's but
#     the moment of inertia (the spec's formula, an open question); as
#     every file is identical but line 5 of Floating_Bodies.txt (I);
#   - the legacy stops (body type 3 and 4 as in G21, G22; a wedge with a
#     wavemaker; a 41st body) and unusable answers are refused: exit status
#     1, one message naming the deck line and the answer, nothing written;
#   - the body particle velocities follow u = U - Omega (z - Zc),
#     w = W + Omega (x - Xc) (Omega anticlockwise) with the note line about
#     the solver's opposite sign (floating-bodies.md 10 item 2);
#   - Benchmark_4_initialPositions.dat holds exactly the wedge particles of
#     IPART (nbf+1 .. nbfm), Tsunami_Landslide.txt tan(beta).
# One PASS/FAIL line per check.
set -u
. "$(dirname "$0")/tools/common.sh"
MSPH=${MSPH_GEN_BIN:-$BIN/msph}
[ -x "$MSPH" ] || { fail "c_gen_bodies: $MSPH missing (run make)"; exit 1; }
if [ ! -d "$REF" ]; then skip "c_gen_bodies: $REF not found"; exit 0; fi
TMP=$(tmpdir) || exit 1
trap 'rm -rf "$TMP"' EXIT INT TERM
G=$REF/generator
W5=$REF/W5_box_floating_square_dalrymple
W6=$REF/W6_box_floating_two_bodies_monaghan
W7=$REF/W7_wedge_beach_dalrymple

# 1. the reference folders: generator files identical (a refusal is a FAIL)
for r in $G/G18_three_squares_monaghan_angles $G/G20_wedge_monaghan_dxW_double \
         $G/G23_two_squares_dalrymple_correctp_double $G/G24_beach_wedge_and_square_body \
         $W5 $W5/periodic_variant $W6 $W6/contact_variant $W6/double_variant $W7; do
  [ -d "$r" ] || { fail "c_gen_bodies: $r missing"; continue; }
  out=$(GEN="$MSPH gen" GEN_TAKES_PATH=1 GEN_ONLY=1 "$REPO/tests/tools/check_ref_folder.sh" "$r")
  case $out in
    PASS*"generator files identical"*) pass "c_gen_bodies ${out#PASS }" ;;
    PASS*) fail "c_gen_bodies ${r#$REF/}: the generator refused: ${out#PASS }" ;;
    *) fail "c_gen_bodies ${out#FAIL }" ;;
  esac
done

# refuse NAME LINE ITEM DECK [TEXT]: msph gen DECK in an empty folder must
# exit 1 with one message "msph: DECK line LINE: ITEM..." (containing
# TEXT) and write nothing; and the message after "line LINE: " must be
# word for word legacy_f's (SPHYSICSgen_2D on the same deck)
FGEN=$BIN/SPHYSICSgen_2D
refuse() {
  local name=$1 line=$2 item=$3 deck=$4 text=${5:-} run=$TMP/run_$1 rc msg why=""
  mkdir -p "$run"
  (cd "$run" && "$MSPH" gen "$deck" > "$TMP/out.txt" 2> "$TMP/err.txt"); rc=$?
  msg=$(cat "$TMP/err.txt")
  [ $rc -eq 1 ] || why="$why exit status $rc, expected 1;"
  case $msg in "msph: $deck line $line: $item"*) ;; *) why="$why message does not name line $line / '$item';" ;; esac
  [ -z "$text" ] || grep -qF -- "$text" <<< "$msg" || why="$why no '$text' in the message;"
  [ "$(printf '%s\n' "$msg" | wc -l)" -eq 1 ] || why="$why not one line;"
  [ -z "$(ls "$run")" ] || why="$why files written: $(ls "$run" | tr '\n' ' ');"
  if [ -x "$FGEN" ]; then
    local frun=$TMP/frun_$1 fmsg
    mkdir -p "$frun"
    fmsg=$(cd "$frun" && "$FGEN" < "$deck" 2>&1 >/dev/null)
    [ "${fmsg#*"line $line: "}" = "${msg#*"line $line: "}" ] ||
      why="$why wording differs from legacy_f's [$fmsg];"
  fi
  if [ -z "$why" ]; then pass "c_gen_bodies refuses $name -> ${msg#"msph: "}"
  else fail "c_gen_bodies refuses $name:$why $msg"; fi
}
# edit SRC OUT AWK: OUT = SRC through the awk program
edit() { awk "$3" "$1" > "$2"; }

# 2. Antifer: generated; every file identical to the legacy's but line 5
# of Floating_Bodies.txt (its moment of inertia, an open spec question),
# which differs, and a note: line says so
for c in G17_antifer_dalrymple_bcc_rotated G19_antifer_monaghan_bcc_correctp; do
  w=$TMP/antifer_$c; mkdir -p "$w"
  (cd "$w" && "$MSPH" gen "$G/$c/deck.txt" > gen.log 2>&1)
  bad=$(cmp_files "$G/$c" "$w" ${GEN_FILES/Floating_Bodies.txt/})
  fbd=$(diff <(sed 5d "$G/$c/Floating_Bodies.txt") <(sed 5d "$w/Floating_Bodies.txt" 2>/dev/null) > /dev/null || echo " Floating_Bodies.txt(but line 5)")
  same5=$(cmp -s <(sed -n 5p "$G/$c/Floating_Bodies.txt") <(sed -n 5p "$w/Floating_Bodies.txt") && echo " line 5 no longer differs")
  if [ -z "$bad$fbd$same5" ] && grep -q "note: floating body 1 (Antifer): its moment of inertia I = " "$w/gen.log"; then
    pass "c_gen_bodies $c: layout, fill exclusion, M, centre identical, with the note on I ($(sed -n 5p "$w/Floating_Bodies.txt" | tr -d ' ') against the legacy's $(sed -n 5p "$G/$c/Floating_Bodies.txt" | tr -d ' '))"
  else
    fail "c_gen_bodies $c: differ:$bad$fbd$same5 (or no note)"
  fi
done

# 3. the legacy stops and bad answers
refuse body_type_3 25 "floating body type" "$G/G21_body_type3_stops/deck.txt" "Invalid Option / Not yet coded"
refuse body_type_4 25 "floating body type" "$G/G22_body_type4_stops/deck.txt" "write your own subroutine"
edit "$REF/W2_beach_piston_obstacle_dalrymple_double/deck.txt" "$TMP/wedge_wm.txt" 'NR==42 {sub(/^[^ \t]*/, "1")} {print}'
refuse wedge_with_wavemaker 42 "add sliding wedge" "$TMP/wedge_wm.txt" "together with a wavemaker"
edit "$W7/deck.txt" "$TMP/wedge_flat.txt" 'NR==20 {sub(/^[^ \t]*/, "0.0")} {print}'
refuse wedge_on_flat_beach 25 "add sliding wedge" "$TMP/wedge_flat.txt" "slope of 0 degrees"
edit "$W7/deck.txt" "$TMP/wedge_len0.txt" 'NR==28 {sub(/^[^ \t]*/, "0.0,0.3,0.4")} {print}'
refuse wedge_length_0 28 "wedge block length, height, width" "$TMP/wedge_len0.txt"
edit "$W5/deck.txt" "$TMP/fb_dim0.txt" 'NR==27 {sub(/^[^ \t]*/, "0.3,0.0")} {print}'
refuse body_height_0 27 "floating body X, Z dimensions" "$TMP/fb_dim0.txt" "must be > 0"
edit "$W5/deck.txt" "$TMP/fb_sw0.txt" 'NR==28 {sub(/^[^ \t]*/, "0.0")} {print}'
refuse body_specific_weight_0 28 "floating body specific weight" "$TMP/fb_sw0.txt"
# bodies 2..N: small squares in a row (body k at x = 0.05 + 0.035 k,
# z = 0.1), 9 deck lines each from line 34; the last "another" answer
# (line 34 + 9 (N - 1)) is 1
bodies() {
  awk -v n="$1" 'NR==34 {for (k = 2; k <= n; k++) {print "1  another floating body"; print "1  square";
    print "0.02,0.02"; print "0.6"; printf "%.3f,0.1\n", 0.05 + 0.035 * k; print "0.0,0.0"; print "0.0,0.0";
    print "0.0,0.0"; print "0.0"}; print "1  another floating body: one too many"; next} {print}' "$W5/deck.txt"
}
bodies 40 > "$TMP/fb41.txt"
refuse body_41 385 "add another floating body" "$TMP/fb41.txt" "more than 40 floating bodies"
bodies 22 | awk 'NR==223 {sub(/^[^ \t]*/, "0")} {print}' > "$TMP/fb22.txt"
w=$TMP/fb22; mkdir -p "$w"
if (cd "$w" && "$MSPH" gen "$TMP/fb22.txt" > gen.log 2>&1) &&
   [ "$(sed -n 213p "$w/Floating_Bodies.txt" | tr -d ' ')" = 22 ] &&
   grep -q "note: 22 floating bodies: the solver reads at most 21" "$w/gen.log" &&
   [ "$(grep -c . "$w/Floating_Bodies.txt")" -eq $((2 + 22 * 10)) ]; then
  pass "c_gen_bodies 22 bodies: generated, 22 blocks in Floating_Bodies.txt, a note that the solver reads 21"
else
  fail "c_gen_bodies 22 bodies: $(tail -2 "$w/gen.log" | tr '\n' ' ')"
fi

# 4. the body velocities: Omega anticlockwise, checked on G18 (body 2:
# U, W = 0.2, 0.1, Omega = -1.5, rotated -30 deg) from IPART and
# Floating_Bodies.txt, and the note on the Omega sign
w=$TMP/g18; mkdir -p "$w"
(cd "$w" && "$MSPH" gen "$G/G18_three_squares_monaghan_angles/deck.txt" > gen.log 2>&1)
res=$(awk '
  FILENAME ~ /Floating/ {f[++nf] = $0; next}
  {x[FNR] = substr($0, 1, 16) + 0; z[FNR] = substr($0, 17, 16) + 0; u[FNR] = substr($0, 33, 16) + 0; w[FNR] = substr($0, 49, 16) + 0}
  END {
    i0 = f[2] + 1; bad = 0; cnt = 0
    for (k = 3; k + 9 <= nf; k += 10) {
      split(f[k + 7], c); split(f[k + 8], v); last = f[k + 9] + 0
      for (i = i0; i <= last; i++) {
        uu = v[1] - v[3] * (z[i] - c[2]); ww = v[2] + v[3] * (x[i] - c[1])
        if ((uu - u[i])^2 + (ww - w[i])^2 > 1e-12) bad++
        if (v[3] != 0) cnt++
      }
      i0 = last + 1
    }
    print bad, cnt
  }' "$w/Floating_Bodies.txt" "$w/IPART")
if [ "$res" = "0 28" ] && grep -q "note: floating body [0-9]*: Omega = .* is applied anticlockwise.*floating-bodies.md 10 item 2" "$w/gen.log"; then
  pass "c_gen_bodies G18: body velocities u = U - Omega (z - Zc), w = W + Omega (x - Xc) (28 spinning particles), note on the Omega sign"
else
  fail "c_gen_bodies G18: body velocities or the Omega note wrong (mismatches, spinning: $res)"
fi

# 5. the wedge files of W7: the positions file holds the wedge rows of
# IPART (nbf+1 .. nbfm, companions included), Tsunami_Landslide.txt the
# flag and tan(25 deg)
w=$TMP/w7; mkdir -p "$w"
(cd "$w" && "$MSPH" gen "$W7/deck.txt" > gen.log 2>&1)
nbfm=$(sed -n 2p "$w/Floating_Bodies.txt" | tr -d ' ')
nbf=$(sed -n 7p "$w/matlabin" | tr -d ' ')
rows=$(awk -v a="$nbf" -v b="$nbfm" 'FNR == NR {if (FNR > a && FNR <= b) p[FNR - a] = sprintf("%.9e %.9e", substr($0, 1, 16), substr($0, 17, 16)); next}
  {if (sprintf("%.9e %.9e", $1, $2) != p[FNR]) bad++; n++} END {print n + 0, bad + 0, b - a}' "$w/IPART" "$w/Benchmark_4_initialPositions.dat")
set -- $rows
if [ "$1" -gt 0 ] && [ "$1" = "$3" ] && [ "$2" = 0 ] &&
   [ "$(tr -s ' \n' ' ' < "$w/Tsunami_Landslide.txt")" = " 1 0.466307670 " ] &&
   grep -q "note: the solver moves the wedge with Benchmark_4_run30.txt" "$w/gen.log"; then
  pass "c_gen_bodies W7: Benchmark_4_initialPositions.dat = the $1 wedge particles nbf+1..nbfm of IPART; Tsunami_Landslide.txt 1, tan(beta)"
else
  fail "c_gen_bodies W7: wedge files wrong (rows, mismatches, nbfm-nbf: $rows; Tsunami: $(tr '\n' ' ' < "$w/Tsunami_Landslide.txt"))"
fi
# a BOX never has the wedge: flag 0 alone, no positions file
if [ "$(tr -s ' \n' ' ' < "$TMP/g18/Tsunami_Landslide.txt")" = " 0 " ] &&
   [ ! -e "$TMP/g18/Benchmark_4_initialPositions.dat" ]; then
  pass "c_gen_bodies G18 (BOX): Tsunami_Landslide.txt holds the flag 0 only, no Benchmark_4_initialPositions.dat"
else
  fail "c_gen_bodies G18 (BOX): Tsunami_Landslide.txt or a stray Benchmark_4_initialPositions.dat"
fi
exit $FAILED
