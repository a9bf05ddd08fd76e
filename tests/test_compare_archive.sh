#!/usr/bin/env bash
# msph-compare --pack / --unpack (issue 3): for every folder of
# ../shared/sphysics-ref (generator/ ones included) pack then unpack gives
# the folder back byte for byte, the numeric files are stored as tables,
# the archive is smaller than the text, and the folder agrees with its
# archive (both ways round).  Also: packing is deterministic, a hand-edited
# numeric file is kept as bytes and still comes back exactly, and an
# archive compared with a changed run reports the change.
set -u
. "$(dirname "$0")/tools/common.sh"
C=$BIN/msph-compare
if [ ! -x "$C" ]; then fail "compare_archive: $C not built (make)"; exit 0; fi
if [ ! -d "$REF" ]; then skip "compare_archive: $REF not found"; exit 0; fi
w=$(tmpdir); trap 'rm -rf "$w"' EXIT

check_folder() {
  local d=$1 n; n=$(basename "$d")
  local a=$w/$n.h5 out
  if ! out=$("$C" --pack "$d" "$a" 2>&1); then fail "$n: --pack failed: $out"; return; fi
  if grep -q "note:" <<< "$out"; then fail "$n: a numeric file was kept as bytes: $out"; return; fi
  if ! "$C" --unpack "$a" "$w/$n.out" > /dev/null 2>&1; then fail "$n: --unpack failed"; return; fi
  if ! diff -r "$d" "$w/$n.out" > /dev/null; then fail "$n: unpacked folder differs: $(diff -rq "$d" "$w/$n.out" | head -3)"; return; fi
  local text arch tables want
  text=$(find "$d" -type f -printf '%s\n' | awk '{s += $1} END {print s}')
  arch=$(stat -c %s "$a")
  # (a folder of a few small files, such as a generator stop, costs more
  # than its text in HDF5's fixed overhead; the size claim is for runs)
  if [ "$text" -gt 65536 ] && [ "$arch" -ge "$text" ]; then fail "$n: archive $arch bytes, not smaller than the text ($text)"; return; fi
  # every particle/energy/dt/restart/vort file is a table
  tables=$("$C" --list "$a" | awk 'NR > 1 && $2 != "bytes"' | wc -l)
  # (in the folder and its variant sub-folders)
  want=$(cd "$d" && find . -type f | sed 's:.*/::' | grep -cE '^(IPART|EPART|PART_[0-9]+|DETPART_[0-9]+|VORT_[0-9]+|DT|ENERGY|RESTART)$')
  if [ "$tables" -ne "$want" ]; then fail "$n: $tables tables in the archive, expected $want"; return; fi
  if ! "$C" "$d" "$a" > "$w/$n.cmp1" 2>&1; then fail "$n: folder vs its archive: $(tail -1 "$w/$n.cmp1")"; return; fi
  if ! "$C" --ulp 0 "$a" "$d" > "$w/$n.cmp2" 2>&1; then fail "$n: archive vs its folder (--ulp 0): $(tail -1 "$w/$n.cmp2")"; return; fi
  pass "$n: pack/unpack byte-identical, $tables tables, archive $arch of $text bytes ($((100 * arch / text)) %), agrees with its folder"
}

# two folders at a time
export C w; export -f check_folder pass fail
ls -d "$REF"/*/ "$REF"/generator/*/ | sed 's:/$::' | grep -v '/generator$' |
  xargs -P 2 -I{} bash -c 'check_folder "$1"' _ {}

V1=$REF/V1_dambreak_wendland_mls V2=$REF/V2_dambreak_cubic_nofilter_double
# the XZ kind recorded in the archive, and used from it
"$C" --list "$w/V2_dambreak_cubic_nofilter_double.h5" | head -1 | grep -q 'xz_kind 8 (from deck.txt)' \
  && pass "double folder: archive records xz_kind 8" || fail "double folder: xz_kind not 8 in the archive"
"$C" --list "$w/V1_dambreak_wendland_mls.h5" | grep -E '^PART_0002 +part .* 5123 x 7 values +time 0.0203292146 +step 120' > /dev/null \
  && pass "a frame's table carries rows, columns, time and step (frames.txt)" || fail "PART_0002 attributes: $("$C" --list "$w/V1_dambreak_wendland_mls.h5" | grep PART_0002)"
"$C" "$w/V2_dambreak_cubic_nofilter_double.h5" "$V2" | grep -q 'xz 8 from deck.txt' \
  && pass "archive gives its XZ kind to the comparison" || fail "archive XZ kind not used"

# deterministic: packing twice gives the same bytes
"$C" --pack "$V1" "$w/again.h5" > /dev/null
cmp -s "$w/again.h5" "$w/V1_dambreak_wendland_mls.h5" && pass "packing is deterministic" || fail "packing the same folder twice gives different archives"

# an archive against a changed run: the change is found, where it is
cp -r "$V1" "$w/t"; chmod -R u+w "$w/t"
sed -i '1234s/^\(.\{66\}\)[0-9]/\19/' "$w/t/PART_0006"
out=$("$C" "$w/V1_dambreak_wendland_mls.h5" "$w/t" 2>&1); rc=$?
[ $rc -eq 1 ] && grep -q "first difference: PART_0006 (row 1234, column rho)" <<< "$out" \
  && pass "archive vs changed run: exit 1, PART_0006 row 1234 column rho" || fail "archive vs changed run: exit $rc: $(echo "$out" | tail -2 | tr '\n' ' ')"
out=$("$C" "$w/V1_dambreak_wendland_mls.h5" "$w/t/PART_0006" 2>&1); rc=$?
[ $rc -eq 1 ] && pass "archive vs a single changed file: exit 1" || fail "archive vs a single changed file: exit $rc"
"$C" "$w/V1_dambreak_wendland_mls.h5" "$w/V1_dambreak_wendland_mls.out" > /dev/null \
  && pass "archive vs its unpacked folder agrees" || fail "archive vs its unpacked folder"
"$C" "$w/V1_dambreak_wendland_mls.h5" "$w/again.h5" > /dev/null \
  && pass "archive vs archive agrees" || fail "archive vs archive"

# the writers reproduce gfortran's layouts (spec file-formats.md 1.1, 1.2):
# E16.8 with negative zero and three-digit exponents, REAL(4) list-directed
# in fixed and exponent form; such files must be stored as tables
mkdir "$w/fmt"
printf '%s\n' ' time dt1 dt2 dt_new' \
  '   2.00000000      0.500000000       280285.719       123456792.    ' \
  '   0.00000000      -0.00000000      -1.00000000       3.90322953E-02' \
  '  -2.99999992E-05   1.00000000E+09   9.99999940E-02   999999936.    ' > "$w/fmt/DT"
printf '%s\n' '  0.10000000+101 -0.00000000E+00 -0.15000000E-01  0.10000000-101  0.99999999E+99  0.12345678E-99  0.00000000E+00' \
  ' -0.10021974E+04  0.44999999E+00  0.30000000E-01 -0.29999999E-01  0.10000000E+01 -0.99999997E-04  0.10000000E+04' > "$w/fmt/PART_0001"
printf '%s\n' '   18211  0.29802003E+01     149  0.17118869E-03' > "$w/fmt/RESTART"
printf '%s\n' '  0.00000000E+00' ' -0.12345678E+03' > "$w/fmt/VORT_0001"
out=$("$C" --pack "$w/fmt" "$w/fmt.h5" 2>&1)
tables=$("$C" --list "$w/fmt.h5" | awk 'NR > 1 && $2 != "bytes"' | wc -l)
[ "$tables" -eq 4 ] && ! grep -q note <<< "$out" \
  && pass "gfortran E16.8, I8 and list-directed layouts are written back exactly (4 tables)" || fail "format round trip: $tables tables: $out"
"$C" --unpack "$w/fmt.h5" "$w/fmt.out" > /dev/null && diff -r "$w/fmt" "$w/fmt.out" > /dev/null \
  && pass "format round trip is byte-identical" || fail "format round trip differs: $(diff -r "$w/fmt" "$w/fmt.out" | head -4)"

# hand-edited numeric files (odd spacing, unparsable) are kept as bytes
cp "$V1/PART_0006" "$w/t/PART_0006"
sed -i '10s/^  0/ +0/' "$w/t/PART_0006"          # parses, but not the E16.8 text
sed -i '3s/E-0/E-x/' "$w/t/ENERGY"                # does not parse
printf 'hello\n' > "$w/t/VORT_0001"               # does not parse
out=$("$C" --pack "$w/t" "$w/t.h5" 2>&1); rc=$?
[ $rc -eq 0 ] && [ "$(grep -c 'stored as bytes' <<< "$out")" -eq 3 ] \
  && pass "hand-edited numeric files are packed as bytes, with a note" || fail "hand-edited files: exit $rc: $out"
"$C" --unpack "$w/t.h5" "$w/t.out" > /dev/null && diff -r "$w/t" "$w/t.out" > /dev/null \
  && pass "hand-edited files come back byte for byte" || fail "hand-edited files do not come back exactly"
"$C" --skip ENERGY --skip 'VORT_*' "$w/t.h5" "$w/t" > /dev/null \
  && pass "a bytes-stored PART file is compared as numbers from the archive" || fail "bytes-stored PART file"
out=$("$C" "$w/t.h5" "$w/t" 2>&1); rc=$?
[ $rc -eq 2 ] && grep -q "t.h5:ENERGY line 3" <<< "$out" \
  && pass "an unparsable file stored as bytes is still exit 2 (archive:file line)" || fail "unparsable file from the archive: exit $rc"

# --only / --skip when packing, empty files, empty folders
mkdir -p "$w/e/sub/empty"; : > "$w/e/MovingBodyHistory.out"; cp "$V1/RESTART" "$w/e/sub/"
"$C" --pack "$w/e" "$w/e.h5" > /dev/null && "$C" --unpack "$w/e.h5" "$w/e.out" > /dev/null && diff -r "$w/e" "$w/e.out" > /dev/null \
  && pass "empty files, sub-folders and empty folders come back" || fail "empty files / folders: $(diff -rq "$w/e" "$w/e.out" 2>&1 | head -2)"
"$C" --pack "$V1" "$w/only.h5" --only 'PART_*' > /dev/null
n=$("$C" --list "$w/only.h5" | awk 'NR > 1' | wc -l)
[ "$n" -eq 9 ] && pass "--pack --only PART_*: 9 files" || fail "--pack --only PART_*: $n files"
"$C" --pack "$V1" "$w/skip.h5" --skip dumps > /dev/null
"$C" --list "$w/skip.h5" | grep -q dumps && fail "--pack --skip dumps kept dumps/" || pass "--pack --skip dumps leaves the sub-folder out"
exit 0
