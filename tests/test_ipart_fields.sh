#!/usr/bin/env bash
# A TAB or a CR inside a field of IPART (issue 17, item 9): gfortran's
# E16.8 read refuses it, and so does legacy_f ("IPART line 400: field 5
# (rho): not a number"; at a CR gfortran ends the record: "field 6 (p):
# blank"); msph read the field with the TAB dropped, a
# density of 9.97 for 1000.997, and ran on.  Now both refuse, naming the
# line and the field, before writing anything.  The fuzzed reproducer:
# `sed -i '400s/^\(.\{68\}\)./\1\t/' IPART` on the files of inputs/short/s02.
set -u
. "$(dirname "$0")/tools/common.sh"
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
deck=$(ls "$REPO"/inputs/short/s02_*.txt)
gen_folder "$deck" "$w/base" ||
  { fail "ipart_fields: the generator failed on $deck"; exit 1; }
for c in tab cr; do
  case $c in tab) ch='\t' ;; cr) ch='\r' ;; esac
  for p in lf c; do
    case $p in lf) prog=("$BIN/SPHYSICS_2D") ;; c) prog=("$BIN/msph" solve) ;; esac
    d=$w/$c.$p; cp -r "$w/base" "$d"
    sed -i "400s/^\(.\{68\}\)./\1$ch/" "$d/IPART"
    (cd "$d" && timeout 60 "${prog[@]}" > out.log 2>&1); rc=$?
    # (gfortran ends the record at a CR: legacy_f finds field 6 blank)
    if [ $rc != 0 ] && grep -a -q 'IPART line 400: field \(5 (rho): not a number\|6 (p): blank\)' "$d/out.log"; then
      pass "ipart_fields $p: a $c inside field 5 of IPART line 400 refused (status $rc)"
    else
      fail "ipart_fields $p: a $c inside field 5 of IPART line 400 (status $rc): $(tail -1 "$d/out.log")"
    fi
    ls "$d" | grep -q -e '^PART_' -e '^DT$' && fail "ipart_fields $p: files written before the refusal ($c)" ||
      pass "ipart_fields $p: nothing written before the refusal ($c)"
  done
done
exit $FAILED
