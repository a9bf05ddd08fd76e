#!/usr/bin/env bash
# solver_badinput.sh legacy|msph -- the solver bad-input cases, shared by
# tests/test_legacy_f_badinput.sh (SPHYSICS_2D) and
# tests/test_msph_badinput.sh (msph solve).  Each case breaks one input
# file of a valid run folder; the solver must stop with a non-zero status
# and a message naming the file, the line and the item (the regex of the
# case for that program), never a raw runtime error, and must leave the
# output files already in the folder untouched.
set -u
. "$(dirname "$0")/common.sh"
mode=$1
case $mode in
  legacy) solver="$BIN/SPHYSICS_2D"; prog=SPHYSICS_2D ;;
  msph)   solver="$BIN/msph solve"; prog=msph ;;
  *) echo "usage: $0 legacy|msph" >&2; exit 2 ;;
esac
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
"$REPO/tests/tools/run_case.sh" "$REPO/inputs/short/s01_gaussian_pc_artificial.txt" "$w/base" >/dev/null
"$REPO/tests/tools/run_case.sh" "$REPO/inputs/short/s04_wendland_pc_mls_monaghan.txt" "$w/mbase" >/dev/null
"$REPO/tests/tools/run_case.sh" "$REPO/inputs/short/s10_microsph_disc_cubic_pc_laminar_periodic.txt" "$w/msbase" >/dev/null

# case NAME BASE LEGACY-REGEX MSPH-REGEX SETUP-COMMAND
case_() {
  local name=$1 from=$2 want=$3
  [ "$mode" = msph ] && want=$4
  shift 4
  local d=$w/$name; rm -rf "$d"; cp -r "$from" "$d"
  (cd "$d" && eval "$@")
  echo sentinel > "$d/DT"; echo sentinel > "$d/ENERGY"
  (cd "$d" && $solver > out.txt 2> err.txt); local rc=$?
  local msg; msg=$(head -1 "$d/err.txt")
  if [ $rc -eq 0 ]; then fail "$name: exit status 0"; return; fi
  if grep -qiE 'runtime error|backtrace|segmentation|sanitizer' "$d/err.txt" "$d/out.txt"; then fail "$name: raw runtime error: $msg"; return; fi
  if ! grep -qE "^$prog: $want" "$d/err.txt"; then fail "$name: message '$msg' does not match '$prog: $want'"; return; fi
  if [ "$(cat "$d/DT")" != sentinel ] || [ "$(cat "$d/ENERGY")" != sentinel ]; then fail "$name: existing output overwritten"; return; fi
  if ls "$d" | grep -q '\.partial$'; then fail "$name: partial file left"; return; fi
  pass "$name: $msg"
}
S="$w/base"; M="$w/mbase"
case_ indat_missing    $S 'INDAT: cannot open' 'INDAT: cannot open' 'rm INDAT'
case_ indat_truncated  $S 'INDAT line 31: tmax: missing' 'INDAT line 31: tmax: end of input' 'head -30 INDAT > x && mv x INDAT'
case_ indat_nonnumber  $S 'INDAT line 11: h_SWL: not a number' 'INDAT line 11: h_SWL: .*is not a number' 'sed -i "11s/.*/  two metres/" INDAT'
case_ indat_decimal_int $S 'INDAT line 26: np: not an integer' 'INDAT line 26: np: .*is not an integer' 'sed -i "26s/.*/  658.0/" INDAT'
case_ indat_np_limit   $S 'INDAT line 26: np: 100000: over the legacy limit' 'IPART line 659: particle: missing' 'sed -i "26s/.*/  100000/" INDAT'
case_ indat_nb_limit   $S 'INDAT line 27: nb: 12000: over the legacy limit' 'INDAT line 27: nb: 12000: must lie in 0..np' 'sed -i "27s/.*/  12000/" INDAT'
case_ indat_beeman     $S 'INDAT line 2: i_algorithm: 4: Beeman' 'INDAT line 2: i_algorithm: 4: Beeman' 'sed -i "2s/.*/  4/" INDAT'
case_ indat_morris     $S 'INDAT line 10: i_EoS: 3: only the Tait' 'INDAT line 10: i_EoS: 3: only the Tait' 'sed -i "10s/.*/  3/" INDAT'
case_ indat_kernel     $S 'INDAT line 1: i_kernel: 4: kernel must be' 'INDAT line 1: i_kernel: 4: kernel must be' 'sed -i "1s/.*/  4/" INDAT'
case_ indat_negative_dx $S 'INDAT line 22: dx: .*must be positive' 'INDAT line 22: dx: .*must be positive' 'sed -i "22s/.*/-3.0000000E-02/" INDAT'
case_ indat_nan        $S 'INDAT line 25: h: not a finite number' 'INDAT line 25: h: .*not a finite' 'sed -i "25s/.*/  NaN/" INDAT'
case_ ipart_missing    $S 'IPART: particles: cannot open' 'IPART: particles: cannot open' 'rm IPART'
case_ ipart_short      $S 'IPART line 658: particle: missing' 'IPART line 658: particle: missing' 'head -657 IPART > x && mv x IPART'
case_ ipart_nonnumber  $S 'IPART line 5: field 3 \(u\): not a number' 'IPART line 5: field 3 \(u\): not a number' 'sed -i "5s/^\(.\{32\}\).\{16\}/\1  0.0000000x+00/" IPART'
case_ ipart_blank      $S 'IPART line 7: field 7 \(m\): blank' 'IPART line 7: field 7 \(m\): blank' 'sed -i "7s/^\(.\{96\}\).*/\1/" IPART'
case_ ipart_zero_rho   $S 'IPART line 9: field 5 \(rho\): density must be positive' 'IPART line 9: field 5 \(rho\): density must be positive' 'sed -i "9s/^\(.\{64\}\).\{16\}/\1  0.00000000E+00/" IPART'
case_ gate_missing     $S 'gate: cannot open' 'gate: cannot open' 'rm gate'
case_ gate_truncated   $S 'gate line 2: first gate particle: missing' 'gate line 2: first gate particle: end of input' 'echo "           1" > gate'
# a floating-body flag of 1 with nothing after it, a wedge flag of 1
# without tan(slope) (issue 13: both are read now)
case_ floating_body    $S 'Floating_Bodies.txt line 2: nbfm: missing' 'Floating_Bodies.txt line 2: nbfm: end of input' 'echo "           1" > Floating_Bodies.txt'
case_ wedge            $S 'Tsunami_Landslide.txt line 2: tan\(slope\): missing' 'Tsunami_Landslide.txt line 2: tan\(slope\): end of input' 'echo "           1" > Tsunami_Landslide.txt'
case_ restart_missing  $S 'RESTART: cannot open' 'RESTART: cannot open' 'sed -i "37s/.*/           1/" INDAT; rm -f RESTART'
case_ restart_garbage  $S 'RESTART line 1: itime, time, ngrab, dt: not in the layout' 'RESTART line 1: itime, time, ngrab, dt: not in the layout' 'sed -i "37s/.*/           1/" INDAT; echo "hello restart" > RESTART'
case_ restart_no_part  $S 'PART_0007: particles: cannot open' 'PART_0007: particles: cannot open' 'sed -i "37s/.*/           1/" INDAT; printf "%8d%16.8E%8d%16.8E\n" 100 0.05 7 1e-4 > RESTART'
case_ normals_missing  $M 'NORMALS.init: cannot open' 'NORMALS.init: cannot open' 'rm NORMALS.init'
case_ normals_badlink  $M 'NORMALS.init line 3: previous/next neighbour: must lie' 'NORMALS.init line 3: previous/next neighbour: must lie' 'sed -i "3s/^\(.\{48\}\).\{6\}/\1  9999/" NORMALS.init'
# the Micro-SPH options file (docs/microsph.md "The MICROSPH file")
U="$w/msbase"
ms_both() { case_ "$1" "$U" "$2" "$2" "$3"; }
ms_both microsph_negative_sigma 'MICROSPH line 3: sigma: must not be negative' 'sed -i "3s/.*/ sigma  -1.0/" MICROSPH'
ms_both microsph_model       'MICROSPH line 5: adhesion_model: must be 1 or 2' 'sed -i "5s/.*/ adhesion_model 3/" MICROSPH'
ms_both microsph_keyword     'MICROSPH line 4: eps_n: expected "eps_n values..."' 'sed -i "4s/eps_n/eps_m/" MICROSPH'
ms_both microsph_nonnumber   'MICROSPH line 6: gamma: expected "gamma values..."' 'sed -i "6s/.*/ gamma lots/" MICROSPH'
ms_both microsph_truncated   'MICROSPH line 12: nregion: missing' 'head -11 MICROSPH > x && mv x MICROSPH'
ms_both microsph_nphase      'MICROSPH line 1: nphase: must lie in 1..8' 'sed -i "1s/.*/ nphase 9/" MICROSPH'
ms_both microsph_region_kind 'MICROSPH line 13: region kind: must be 1 \(rectangle\) or 2 \(circle\)' 'sed -i "13s/^\( *region *[0-9]* *\)[0-9]/\13/" MICROSPH'
ms_both microsph_region_phase 'MICROSPH line 14: region phase: must lie in 1..nphase' 'sed -i "14s/^ *region *[0-9]*/ region 7/" MICROSPH'
ms_both microsph_empty_phase 'MICROSPH line 13: phase 2: no fluid particle is in this phase' 'sed -i "13s/.*/ region 2 1 0.001 0.002 0.001 0.002/" MICROSPH'
ms_both microsph_monaghan_g0 'MICROSPH line 7: gravity: repulsive \(Monaghan\) boundaries need g_z' 'sed -i "5s/.*/  1/" INDAT; sed -i "7s/.*/ gravity 0 0/" MICROSPH'
ms_both microsph_restart_cpart 'CPART_0003: phases: cannot open the file, needed to restart' 'sed -i "37s/.*/           1/" INDAT; rm CPART_0003'
ms_both microsph_restart_phase 'CPART_0003 line 5: phase: missing or out of range' 'sed -i "37s/.*/           1/" INDAT; sed -i "5s/^.../  9/" CPART_0003'
# the limits computed by hand from INDAT's h = 3.67695503E-02: 0.25 sqrt(1000 h^3/(2 pi 50)) = 3.144833e-3, 0.125 h^2/0.05 = 3.379999e-3
ms_both microsph_dt_capillary 'INDAT line 30: dt: 0.1000000 is above the capillary limit 0.25 sqrt\(rho0 h\^3/\(2 pi sigma\)\) = 0.3144833E-02$' 'sed -i "30s/.*/  0.1/" INDAT'
ms_both microsph_dt_viscous  'INDAT line 30: dt: 0.1000000E-01 is above the viscous limit 0.125 h\^2/nu_max = 0.3379999E-02$' 'sed -i "30s/.*/  0.01/" INDAT; sed -i "3s/.*/ sigma 0.0/" MICROSPH'
case_ precision_bad    $S 'precision_kind.2D line 1: XZ kind: must be 4' 'precision_kind.2D line 1: XZ kind: must be 4' 'echo "           5" > precision_kind.2D'
exit $FAILED
