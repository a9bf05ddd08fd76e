#!/usr/bin/env bash
# legacy_f solver on malformed input: INDAT, IPART, RESTART, NORMALS.init,
# the object files and precision_kind.2D.  Each case must stop with a
# non-zero status and a message naming the file, the line and the item,
# never a raw Fortran runtime error, and must leave the output files that
# were already in the folder untouched.
set -u
. "$(dirname "$0")/tools/common.sh"
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
base=$w/base
"$REPO/tests/tools/run_case.sh" "$REPO/inputs/short/s01_gaussian_pc_artificial.txt" "$base" >/dev/null
mbase=$w/mbase
"$REPO/tests/tools/run_case.sh" "$REPO/inputs/short/s04_wendland_pc_mls_monaghan.txt" "$mbase" >/dev/null

# case NAME BASE EXPECTED-REGEX SETUP-COMMAND...
case_() {
  local name=$1 from=$2 want=$3; shift 3
  local d=$w/$name; rm -rf "$d"; cp -r "$from" "$d"
  (cd "$d" && eval "$@")
  echo sentinel > "$d/DT"; echo sentinel > "$d/ENERGY"
  (cd "$d" && "$BIN/SPHYSICS_2D" > out.txt 2> err.txt); local rc=$?
  local msg; msg=$(head -1 "$d/err.txt")
  if [ $rc -eq 0 ]; then fail "$name: exit status 0"; return; fi
  if grep -qiE 'runtime error|backtrace|segmentation' "$d/err.txt" "$d/out.txt"; then fail "$name: raw runtime error: $msg"; return; fi
  if ! grep -qE "$want" "$d/err.txt"; then fail "$name: message '$msg' does not match '$want'"; return; fi
  if [ "$(cat "$d/DT")" != sentinel ] || [ "$(cat "$d/ENERGY")" != sentinel ]; then fail "$name: existing output overwritten"; return; fi
  pass "$name: $msg"
}
case_ indat_missing   "$base" 'INDAT: .*cannot open'            'rm INDAT'
case_ indat_truncated "$base" 'INDAT line 31: tmax: missing'    'head -30 INDAT > x && mv x INDAT'
case_ indat_nonnumber "$base" 'INDAT line 11: h_SWL: not a number' 'sed -i "11s/.*/  two metres/" INDAT'
case_ indat_decimal_int "$base" 'INDAT line 26: np: not an integer' 'sed -i "26s/.*/  658.0/" INDAT'
case_ indat_np_limit  "$base" 'INDAT line 26: np: 100000: over the legacy limit' 'sed -i "26s/.*/  100000/" INDAT'
case_ indat_nb_limit  "$base" 'INDAT line 27: nb: 12000: over the legacy limit' 'sed -i "27s/.*/  12000/" INDAT'
case_ indat_beeman    "$base" 'INDAT line 2: i_algorithm: 4: Beeman' 'sed -i "2s/.*/  4/" INDAT'
case_ indat_morris    "$base" 'INDAT line 10: i_EoS: 3: only the Tait' 'sed -i "10s/.*/  3/" INDAT'
case_ indat_kernel    "$base" 'INDAT line 1: i_kernel: 4: kernel must be' 'sed -i "1s/.*/  4/" INDAT'
case_ indat_negative_dx "$base" 'INDAT line 22: dx: .*must be positive' 'sed -i "22s/.*/-3.0000000E-02/" INDAT'
case_ indat_nan       "$base" 'INDAT line 25: h: not a finite number' 'sed -i "25s/.*/  NaN/" INDAT'
case_ ipart_missing   "$base" 'IPART: particles: cannot open'   'rm IPART'
case_ ipart_short     "$base" 'IPART line 658: particle: missing' 'head -657 IPART > x && mv x IPART'
case_ ipart_nonnumber "$base" 'IPART line 5: field 3 \(u\): not a number' 'sed -i "5s/^\(.\{32\}\).\{16\}/\1  0.0000000x+00/" IPART'
case_ ipart_blank     "$base" 'IPART line 7: field 7 \(m\): blank' 'sed -i "7s/^\(.\{96\}\).*/\1/" IPART'
case_ ipart_zero_rho  "$base" 'IPART line 9: field 5 \(rho\): density must be positive' 'sed -i "9s/^\(.\{64\}\).\{16\}/\1  0.00000000E+00/" IPART'
case_ gate_missing    "$base" 'SPHYSICS_2D: gate: cannot open'         'rm gate'
case_ gate_active     "$base" 'gate line 1: object flag: 1: moving objects' 'echo "           1" > gate'
case_ restart_missing "$base" 'RESTART: .*cannot open'          'sed -i "37s/.*/           1/" INDAT; rm -f RESTART'
case_ restart_garbage "$base" 'RESTART line 1: itime, time, ngrab, dt: not in the layout' 'sed -i "37s/.*/           1/" INDAT; echo "hello restart" > RESTART'
case_ restart_no_part "$base" 'PART_0007: particles: cannot open' 'sed -i "37s/.*/           1/" INDAT; printf "%8d%16.8E%8d%16.8E\n" 100 0.05 7 1e-4 > RESTART'
case_ normals_missing "$mbase" 'NORMALS.init: .*cannot open'    'rm NORMALS.init'
case_ normals_badlink "$mbase" 'NORMALS.init line 3: previous/next neighbour: must lie' 'sed -i "3s/^\(.\{48\}\).\{6\}/\1  9999/" NORMALS.init'
case_ precision_bad   "$base" 'precision_kind.2D line 1: XZ kind: must be 4' 'echo "           5" > precision_kind.2D'
exit $FAILED
