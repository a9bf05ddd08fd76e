#!/usr/bin/env bash
# The Riemann-solver answers and the floating-body / wedge refusals of
# msph gen against legacy_f's generator (spec deck-format.md 2, 4.5, 4.6,
# riemann-and-corrections.md 1-2; legacy_f/gen/getdata_gen.f,
# floating_body_2D.f, wedge_2D.f): decks edited from the references W8
# (conservative Riemann solver, predictor-corrector, laminar viscosity,
# a Shepard filter), W5 (one square body), W7 and G20 (the wedge, Dalrymple
# and Monaghan).  A deck both generators accept must give the same files
# (every file of the folder compared byte for byte); a deck legacy_f
# refuses must be refused by msph gen with exit status 1, nothing written,
# at the same deck line and with the same words after "line N: ".
set -u
. "$(dirname "$0")/tools/common.sh"
FGEN=$BIN/SPHYSICSgen_2D
MSPH=${MSPH_GEN_BIN:-$BIN/msph}
for p in "$FGEN" "$MSPH"; do
  [ -x "$p" ] || { fail "c_gen_refusals: $p missing (run make)"; exit 1; }
done
[ -d "$REF" ] || { skip "c_gen_refusals: $REF not found"; exit 0; }
TMP=$(tmpdir) || exit 1
trap 'rm -rf "$TMP"' EXIT INT TERM
W5=$REF/W5_box_floating_square_dalrymple
W7=$REF/W7_wedge_beach_dalrymple
W8=$REF/W8_box_riemann_conservative_tvd_pc_cubic
G20=$REF/generator/G20_wedge_monaghan_dxW_double

# both NAME DECK [LINE]: run both generators on DECK in empty folders.
# Without LINE both must accept and write the same files; with LINE both
# must refuse at that line with the same message
both() {
  local name=$1 deck=$2 line=${3:-} c=$TMP/c_$1 f=$TMP/f_$1 rc frc msg fmsg why=""
  mkdir -p "$c" "$f"
  (cd "$c" && "$MSPH" gen "$deck" > log 2> err); rc=$?
  (cd "$f" && "$FGEN" < "$deck" > log 2> err); frc=$?
  msg=$(cat "$c/err"); fmsg=$(cat "$f/err"); rm -f "$c/log" "$c/err" "$f/log" "$f/err"
  if [ -z "$line" ]; then
    [ $rc -eq 0 ] && [ $frc -eq 0 ] || why="$why status msph $rc, legacy_f $frc ($msg | $fmsg);"
    [ -n "$(ls "$f")" ] || why="$why no files;"
    [ "$(ls "$c")" = "$(ls "$f")" ] || why="$why file lists differ;"
    for x in $(ls "$f"); do cmp -s "$c/$x" "$f/$x" || why="$why $x differs;"; done
    [ -z "$why" ] && pass "c_gen_refusals $name: both generate, $(ls "$f" | wc -l) files identical" ||
      fail "c_gen_refusals $name:$why"
  else
    [ $rc -eq 1 ] || why="$why msph status $rc;"
    [ $frc -ne 0 ] || why="$why legacy_f accepted;"
    case $msg in "msph: $deck line $line: "*) ;; *) why="$why msph does not name line $line;" ;; esac
    case $fmsg in *"<stdin> line $line: "*) ;; *) why="$why legacy_f does not name line $line;" ;; esac
    [ "${msg#*"line $line: "}" = "${fmsg#*"line $line: "}" ] || why="$why wording differs [$fmsg];"
    [ -z "$(ls "$c")" ] || why="$why msph wrote $(ls "$c" | tr '\n' ' ');"
    [ -z "$why" ] && pass "c_gen_refusals $name: both refuse at line $line: ${msg#*"line $line: "}" ||
      fail "c_gen_refusals $name:$why $msg"
  fi
}
# ed SRC NAME AWK: $TMP/NAME.txt = SRC through AWK
ed() { awk "$3" "$1" > "$TMP/$2.txt"; }
first() { echo "NR==$1 {sub(/^[^ \t]*/, \"$2\")}"; }

# Riemann solver (deck line 37 of W8; Q22a TVD, beta_lim on 38)
ed "$W8/deck.txt" riemann_artvisc "$(first 7 1) $(first 8 0.1) {print}"
both riemann_artificial_viscosity "$TMP/riemann_artvisc.txt" 37
ed "$W8/deck.txt" riemann_sps "$(first 7 3) {print}"
both riemann_conservative_sps "$TMP/riemann_sps.txt" 37
ed "$W8/deck.txt" riemann_verlet "$(first 3 2) {print} NR==3 {print \"40\"}"
both riemann_conservative_verlet "$TMP/riemann_verlet.txt" 38
ed "$W8/deck.txt" riemann_2_sps "$(first 7 3) $(first 37 2) {print}"
both riemann_nonconservative_sps "$TMP/riemann_2_sps.txt"
ed "$W8/deck.txt" riemann_2_verlet "$(first 3 2) $(first 37 2) {print} NR==3 {print \"40\"}"
both riemann_nonconservative_verlet_filter_off "$TMP/riemann_2_verlet.txt"
ed "$W8/deck.txt" riemann_nofilter "$(first 4 0) NR==5 {next} $(first 38 0,0.0) {print}"
both riemann_no_filter_no_tvd "$TMP/riemann_nofilter.txt"
ed "$W8/deck.txt" riemann_4 "$(first 37 4) {print}"
both riemann_4 "$TMP/riemann_4.txt" 37

# floating bodies (W5: type on line 26, sizes 27, specific weight 28,
# corner 29)
for t in 3 4 5 0 -1; do
  ed "$W5/deck.txt" "fb_type$t" "$(first 26 "$t") {print}"
  both "body_type_$t" "$TMP/fb_type$t.txt" 26
done
ed "$W5/deck.txt" fb_x0 "$(first 27 0.0,0.1) {print}"
both body_x_0 "$TMP/fb_x0.txt" 27
ed "$W5/deck.txt" fb_sw "$(first 28 -1.0) {print}"
both body_specific_weight_negative "$TMP/fb_sw.txt" 28
ed "$W5/deck.txt" fb_far "$(first 29 1e9,0.1) {print}"
both body_far_away "$TMP/fb_far.txt" 29

# the wedge (W7 Dalrymple: line 25 the flag, 26 delta, 28 sizes; G20
# Monaghan: 29 dxW, dzW)
ed "$W7/deck.txt" wd_h0 "$(first 28 0.45,0.0,0.4) {print}"
both wedge_height_0 "$TMP/wd_h0.txt" 28
ed "$W7/deck.txt" wd_high "$(first 26 5.0) {print}"
both wedge_outside_domain "$TMP/wd_high.txt" 26
ed "$W7/deck.txt" wd_flag2 "$(first 25 2) NR>=26 && NR<=28 {next} {print}"
both wedge_flag_2_means_no "$TMP/wd_flag2.txt"
ed "$G20/deck.txt" wd_dxw "$(first 29 1e-9,0.02) {print}"
both wedge_spacing_tiny "$TMP/wd_dxw.txt" 29
ed "$G20/deck.txt" wd_dxw0 "$(first 29 0.0,0.02) {print}"
both wedge_spacing_0 "$TMP/wd_dxw0.txt" 29
