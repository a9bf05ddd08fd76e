#!/usr/bin/env bash
# msph-compare on the Micro-SPH side files CPART_nnnn, CDETPART_nnnn,
# CEPART (kind microsph, rows (I3,6E16.8,I3): phase colour nabs nx nz curv
# fabs label): exact, --ulp (single precision whatever the XZ kind),
# integer columns compared exactly, --abs/--rel, --envelope with a header
# of its own, report and JSON (column, worst row), step order, unusable
# files (exit 2 with file and line), I3 round trip, pack/unpack
# byte-identical.  Fixture: tests/fixtures/microsph (25 rows of each file
# of a Micro-SPH run, rows 1-2, 767-776 and 913-925).
set -u
. "$(dirname "$0")/tools/common.sh"
C=$BIN/msph-compare
FX=$REPO/tests/fixtures/microsph
if [ ! -x "$C" ]; then fail "compare_microsph: $C not built (make)"; exit 0; fi
w=$(tmpdir); trap 'rm -rf "$w"' EXIT

# fresh: $w/t is a new copy of the fixture
fresh() { rm -rf "$w/t"; cp -r "$FX" "$w/t"; chmod -R u+w "$w/t"; }
# setf FILE ROW START TEXT: replaces the characters of ROW (1-based) from
# column START (1-based) by TEXT
setf() {
  python3 - "$@" <<'EOF'
import sys
path, row, start, text = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]) - 1, sys.argv[4]
lines = open(path).read().split('\n')
l = lines[row - 1]
lines[row - 1] = l[:start] + text + l[start + len(text):]
open(path, 'w').write('\n'.join(lines))
EOF
}
# bump FILE ROW K STEPS: real K (0 colour .. 5 fabs) of ROW moved by STEPS
# float ULPs, written back as E16.8 (the new text must denote that float)
bump() {
  python3 - "$@" <<'EOF'
import struct, sys
path, row, k, steps = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
f32 = lambda x: struct.unpack('f', struct.pack('f', x))[0]
def step(x, n):
    b = struct.unpack('i', struct.pack('f', x))[0]
    return struct.unpack('f', struct.pack('i', b + n if x > 0 else b - n))[0]
def e16(v):
    s = '%.7e' % abs(v); d = s[0] + s[2:9]; e = int(s[10:]) + 1
    return '%16s' % (('-' if v < 0 else '') + '0.' + d + 'E%+03d' % e)
lines = open(path).read().split('\n')
a = 3 + 16 * k
old = lines[row - 1][a:a + 16]
n = step(f32(float(old)), steps); t = e16(n)
if f32(float(t)) != n or t == old: sys.exit('no exact one-ULP text for ' + old)
lines[row - 1] = lines[row - 1][:a] + t + lines[row - 1][a + 16:]
open(path, 'w').write('\n'.join(lines))
EOF
}
# jget EXPR: a value of the JSON report in $OUT (python expression on j)
jget() { python3 -c "import json, sys; j = json.load(sys.stdin); print($1)" <<< "$OUT"; }

# -- a copy agrees; the files are of kind microsph, in step order
fresh
expect 0 "copy of the fixture agrees (exact)" "$C" "$FX" "$w/t"
has "verdict counts every file" "AGREE (exact): 5 files compared"
order=$(echo "$OUT" | awk '$1 == "agree" {printf "%s ", $2}')
[ "$order" = "PART_0001 CPART_0001 EPART CEPART precision_kind.2D " ] \
  && pass "step order: CPART after its PART, CEPART after EPART" || fail "step order: $order"
expect 0 "copy agrees (--ulp 0)" "$C" --ulp 0 "$FX" "$w/t"
expect 0 "copy agrees (--json)" "$C" --json "$FX" "$w/t"
[ "$(jget '[f["kind"] for f in j["files"] if f["name"] == "CPART_0001"][0]')" = microsph ] \
  && pass "JSON kind of CPART_0001 is microsph" || fail "JSON kind of CPART_0001: $(jget '[f["kind"] for f in j["files"]]')"
[ "$(jget '[c["name"] for c in j["files"][1]["columns"]]')" = "['phase', 'colour', 'nabs', 'nx', 'nz', 'curv', 'fabs', 'label']" ] \
  && pass "JSON columns phase colour nabs nx nz curv fabs label" || fail "JSON columns: $(jget 'j["files"][1]["columns"]')"
cp "$w/t/CPART_0001" "$w/t/CDETPART_0002"
expect 0 "CDETPART_0002 compared as a single file" "$C" --json "$w/t/CDETPART_0002" "$w/t/CPART_0001"
[ "$(jget 'j["files"][0]["kind"], j["files"][0]["rows_ref"]')" = "microsph 25" ] \
  && pass "CDETPART is microsph, 25 rows" || fail "CDETPART: $(jget 'j["files"][0]')"

# -- colour moved by one single-precision ULP
fresh; bump "$w/t/CPART_0001" 13 0 1 || fail "could not make a one-ULP change"
expect 1 "1-ULP colour change fails exact" "$C" "$FX" "$w/t"
has "first difference names file, row and column" "first difference: CPART_0001 (row 13, column colour)"
grep -qE '^ +colour +[0-9.e+-]+ +1 +[0-9.e+-]+ +[0-9.e+-]+ +13 ' <<< "$OUT" \
  && pass "column table: colour max ulp 1 at row 13" || fail "column table: $(grep colour <<< "$OUT")"
expect 0 "1-ULP colour change passes --ulp 1" "$C" --ulp 1 "$FX" "$w/t"
expect 1 "1-ULP colour change fails --ulp 0" "$C" --ulp 0 "$FX" "$w/t"
expect 1 "1-ULP colour change fails --abs nabs=1 (other column)" "$C" --abs nabs=1 "$FX" "$w/t"
# single precision even in a double-XZ run
mkdir "$w/r8"; cp "$FX"/* "$w/r8/"
echo "           8   XZ kind" | tee "$w/t/precision_kind.2D" > "$w/r8/precision_kind.2D"
expect 0 "double-XZ run: colour still 1 single ULP (--ulp 1)" "$C" --ulp 1 --json "$w/r8" "$w/t"
[ "$(jget '[c["ulp_precision"] for c in j["files"][1]["columns"]][1:3]')" = "['single', 'single']" ] \
  && pass "JSON: colour, nabs in single ULPs in a double-XZ run" || fail "ulp_precision: $(jget '[c["ulp_precision"] for c in j["files"][1]["columns"]]')"

# -- integer columns: a phase or a label changed by 1 is a difference
fresh; setf "$w/t/CPART_0001" 13 1 "  2"
expect 1 "phase changed by 1 fails exact" "$C" "$FX" "$w/t"
has "report names the phase column" "first difference: CPART_0001 (row 13, column phase)"
has "column table marks phase as integer" "(integer)"
expect 1 "phase changed by 1 fails --ulp 1000" "$C" --ulp 1000 "$FX" "$w/t"
expect 1 "phase changed by 1 fails --abs colour=1" "$C" --abs colour=1 "$FX" "$w/t"
expect 0 "phase changed by 1 passes --abs phase=1 (its own tolerance)" "$C" --abs phase=1 "$FX" "$w/t"
expect 1 "phase changed by 1: --json" "$C" --json --ulp 1000 "$FX" "$w/t"
[ "$(jget '[(c["ulp_precision"], c["max_ulp"], c["worst_row"], c["worst_ref"], c["worst_test"]) for c in j["files"][1]["columns"]][0]')" = "('integer', 1, 13, 1, 2)" ] \
  && pass "JSON: phase integer, distance 1, worst row 13, 1 against 2" || fail "JSON phase: $(jget 'j["files"][1]["columns"][0]')"
fresh; setf "$w/t/CPART_0001" 20 100 "  0"
expect 1 "label changed 1 -> 0 fails --ulp 1000" "$C" --ulp 1000 "$FX" "$w/t"
has "report names the label column" "first difference: CPART_0001 (row 20, column label)"

# -- --abs / --rel around a known change of curv (1e-5 at row 14)
fresh; setf "$w/t/CPART_0001" 14 70 "0.56714368E+01"
expect 0 "curv +1e-5 passes --abs curv=1e-5" "$C" --abs curv=1e-5 "$FX" "$w/t"
expect 1 "curv +1e-5 fails --abs curv=9.9e-6" "$C" --abs curv=9.9e-6 "$FX" "$w/t"
has "--abs report: first bad value" "1 value outside the tolerance, first row 14 column curv"
expect 0 "curv +1e-5 passes --rel curv=1.8e-6" "$C" --rel curv=1.8e-6 "$FX" "$w/t"
expect 1 "curv +1e-5 fails --rel curv=1.7e-6" "$C" --rel curv=1.7e-6 "$FX" "$w/t"
expect 1 "curv +1e-5: --json" "$C" --json "$FX" "$w/t"
[ "$(jget '[(c["worst_row"], c["worst_ref"], c["worst_test"]) for c in j["files"][1]["columns"] if c["name"] == "curv"][0]')" = "(14, 5.6714268, 5.6714368)" ] \
  && pass "JSON: worst particle of curv is row 14 with both values" || fail "JSON curv: $(jget '[c for c in j["files"][1]["columns"] if c["name"] == "curv"]')"

# -- --envelope: the CPART row uses a header of its own
cat > "$w/env.txt" <<'EOF'
microsph fixture
frame          x         z         u         w       rho         p   (comment)
PART_0001   1.00e-07  1.00e-07  1.00e-05  1.00e-05  1.00e-03  1.00e+00
frame     colour      nabs        nx        nz      curv      fabs   (Micro-SPH side files)
CPART_0001  1.00e-07  1.00e-06  1.00e-07  1.00e-07  2.00e-05  1.00e-05
EOF
expect 0 "curv +1e-5 passes an envelope of 2e-5" "$C" --envelope "$w/env.txt" "$FX" "$w/t"
has "CEPART has no envelope row: flagged" "not in the envelope"
expect 1 "curv +1e-5 fails the envelope with --factor 0.4" "$C" --envelope "$w/env.txt" --factor 0.4 "$FX" "$w/t"
has "envelope report names curv" "first difference: CPART_0001 (row 14, column curv)"
setf "$w/t/CPART_0001" 13 1 "  2"
expect 1 "phase change fails the envelope (phase not named)" "$C" --envelope "$w/env.txt" "$FX" "$w/t"
sed -i 's/^frame     colour/frame phase colour/; s/^CPART_0001 /CPART_0001 1 /' "$w/env.txt"
expect 0 "an envelope header may name all 8 columns, phase included" "$C" --envelope "$w/env.txt" "$FX" "$w/t"

# -- step order of the first difference
fresh; cp "$w/t/PART_0001" "$w/t/PART_0002"; mkdir "$w/r"; cp "$FX"/* "$w/r/"; cp "$w/r/PART_0001" "$w/r/PART_0002"
setf "$w/t/CEPART" 3 8 "9"; setf "$w/t/PART_0002" 3 5 "9"; setf "$w/t/CPART_0001" 3 8 "9"
expect 1 "CPART_0001, PART_0002, CEPART changed" "$C" "$w/r" "$w/t"
has "the first difference is CPART_0001 (before PART_0002 and CEPART)" "DIFFER (exact): 3 of 6 files differ, first CPART_0001"
setf "$w/t/PART_0001" 3 5 "9"
expect 1 "PART_0001 changed as well" "$C" "$w/r" "$w/t"
has "the first difference is PART_0001 (before its CPART)" "first PART_0001"

# -- unusable files: exit 2 naming the file and the line
fresh; head -c -40 "$FX/CPART_0001" > "$w/t/CPART_0001"
expect 2 "truncated CPART (cut inside a line): exit 2" "$C" "$FX" "$w/t"
has "message names file and line" "$w/t/CPART_0001 line 25: incomplete last line"
fresh; head -n 24 "$FX/CPART_0001" > "$w/t/CPART_0001"
expect 1 "CPART with a row less: exit 1" "$C" --ulp 1 "$FX" "$w/t"
has "row counts reported" "REF has 25 rows, TEST 24"
fresh; setf "$w/t/CPART_0001" 7 4 "  0.2X262728E-02"
expect 2 "unparsable number in CPART: exit 2" "$C" --ulp 1 "$FX" "$w/t"
has "message names file, line and token" "$w/t/CPART_0001 line 7: '0.2X262728E-02' is not a number"
expect 2 "unparsable number in REF: exit 2" "$C" "$w/t" "$FX"
fresh; setf "$w/t/CPART_0001" 7 1 "1.5"
expect 2 "non-integer phase: exit 2" "$C" "$FX" "$w/t"
has "message names file, line and column" "$w/t/CPART_0001 line 7: 1.5 in column phase is not an integer"
fresh; sed -i '9s/...$//' "$w/t/CPART_0001"
expect 2 "CPART line without its label: exit 2" "$C" "$FX" "$w/t"
has "message gives the count" "$w/t/CPART_0001 line 9: 7 numbers where a microsph file has 8 per line"
OUT=$("$C" --json "$FX" "$w/t" 2> /dev/null); rc=$?
[ $rc -eq 2 ] && pass "unusable file: --json, exit 2" || fail "unusable file: --json exit $rc"
[ "$(jget '[f["status"] for f in j["files"] if f["name"] == "CPART_0001"][0]')" = error ] \
  && pass "JSON status error for the bad CPART" || fail "JSON status: $(jget '[f["status"] for f in j["files"]]')"

# -- I3 round trip: 999, -99, labels that touch the E16.8 before them
fresh
setf "$w/t/CPART_0001" 13 1 "999"; setf "$w/t/CPART_0001" 14 1 "-99"
setf "$w/t/CPART_0001" 15 100 "100"; setf "$w/t/CPART_0001" 16 100 "-10"
setf "$w/t/CPART_0001" 17 100 "999"
expect 0 "CPART with wide I3 values agrees with itself" "$C" --json "$w/t/CPART_0001" "$w/t/CPART_0001"
[ "$(jget 'j["files"][0]["rows_ref"]')" = 25 ] && pass "wide I3 values: 25 rows parsed" || fail "wide I3 rows: $(jget 'j["files"][0]')"
expect 1 "wide I3 values against the fixture" "$C" --json "$FX" "$w/t"
[ "$(jget '[(c["name"], c["n_bad"]) for c in j["files"][1]["columns"] if c["n_bad"]]')" = "[('phase', 2), ('label', 3)]" ] \
  && pass "wide I3 values: 2 phases, 3 labels differ (touching fields split)" || fail "wide I3: $(jget '[(c["name"], c["n_bad"]) for c in j["files"][1]["columns"]]')"
# -0 for 0 (nx of a boundary particle): the same number
cp -r "$w/t" "$w/z"; cp "$FX/CPART_0001" "$w/z/"; setf "$w/z/CPART_0001" 1 52 " -0.00000000E+00"
expect 1 "-0 for 0 in nx differs exactly" "$C" "$FX" "$w/z"
has "exact report: every number the same" "every number is the same at its production precision"
expect 0 "-0 for 0 in nx agrees with --ulp 0" "$C" --ulp 0 "$FX" "$w/z"
setf "$w/t/CPART_0001" 1 52 " -0.00000000E+00"

# -- archives: table dataset with attributes, byte-identical unpack
expect 0 "pack of the fixture" "$C" --pack "$FX" "$w/fx.h5"
grep -q "note:" <<< "$OUT" && fail "pack kept a numeric file as bytes: $OUT" || pass "pack: every numeric file a table"
expect 0 "list of the archive" "$C" --list "$w/fx.h5"
grep -qE '^CPART_0001 +microsph +2575 bytes +25 x 8 values' <<< "$OUT" && grep -qE '^CEPART +microsph .* 25 x 8 values' <<< "$OUT" \
  && pass "CPART_0001 and CEPART stored as 25 x 8 microsph tables" || fail "list: $OUT"
grep -qa 'I3,6E16.8,I3' "$w/fx.h5" && grep -qa 'colour' "$w/fx.h5" && grep -qa 'microsph' "$w/fx.h5" \
  && pass "archive attributes: format I3,6E16.8,I3, columns, kind" || fail "archive attributes missing"
expect 0 "unpack of the fixture archive" "$C" --unpack "$w/fx.h5" "$w/fx.out"
diff -r "$FX" "$w/fx.out" > /dev/null && pass "unpack gives the fixture back byte for byte" || fail "unpacked fixture differs: $(diff -rq "$FX" "$w/fx.out" | head -3)"
expect 0 "the fixture agrees with its archive" "$C" "$w/fx.h5" "$FX"
expect 0 "pack of the folder with wide I3 values and -0" "$C" --pack "$w/t" "$w/t.h5"
grep -q "note:" <<< "$OUT" && fail "wide I3 values were kept as bytes: $OUT" || pass "wide I3 values and -0 stored as a table"
"$C" --unpack "$w/t.h5" "$w/t.out" > /dev/null 2>&1 && diff -r "$w/t" "$w/t.out" > /dev/null \
  && pass "wide I3 values and -0: unpack byte-identical" || fail "wide I3 unpack differs"
expect 1 "archive against a changed folder" "$C" "$w/fx.h5" "$w/t"
has "archive vs folder: first difference in CPART_0001" "first difference: CPART_0001 (row 13, column phase)"
# time and step of a side file: the frames.txt row of its snapshot
fresh; printf '# name step time dt\nPART_0001 120 0.0203292146 1e-4\n' > "$w/t/frames.txt"
"$C" --pack "$w/t" "$w/tf.h5" > /dev/null 2>&1
"$C" --list "$w/tf.h5" | grep -qE '^CPART_0001 +microsph .* time 0.0203292146 +step 120 ' \
  && pass "CPART_0001 takes time and step of PART_0001 from frames.txt" || fail "CPART_0001 time/step: $("$C" --list "$w/tf.h5" | grep CPART)"
# a field the I3 writer cannot give back (C's %3d of 1000) is kept as bytes
fresh; sed -i '13s/^  1/1000/' "$w/t/CPART_0001"
expect 0 "4-digit phase: the file still parses" "$C" "$w/t/CPART_0001" "$w/t/CPART_0001"
expect 0 "4-digit phase: pack" "$C" --pack "$w/t" "$w/t4.h5"
has "4-digit phase: stored as bytes with a note" "CPART_0001: the writer does not give back its exact text; stored as bytes"
"$C" --unpack "$w/t4.h5" "$w/t4.out" > /dev/null 2>&1 && diff -r "$w/t" "$w/t4.out" > /dev/null \
  && pass "4-digit phase: unpack byte-identical" || fail "4-digit phase unpack differs"
# a whole Micro-SPH run: the stored legacy_f outputs of the short deck s10
# (CPART_*, CDETPART_*, CEPART beside the PART files) unpacked, packed
# again with its side files as tables, and unpacked byte-identical
ref=$REPO/compare/reference/s10_microsph_disc_cubic_pc_laminar_periodic.h5
if [ -f "$ref" ]; then
  "$C" --unpack "$ref" "$w/s10" > /dev/null 2>&1 || fail "s10 reference: unpack failed"
  expect 0 "s10 run: pack" "$C" --pack "$w/s10" "$w/s10.h5"
  ntab=$(grep -o "([0-9]* as tables)" <<< "$OUT" | tr -dc 0-9)
  nside=$(ls "$w/s10" | grep -c '^C\(PART_\|DETPART_\|EPART$\)')
  nnum=$(ls "$w/s10" | grep -c '^\(C\?\(PART_\|DETPART_\|EPART$\)\|IPART$\|DT$\|ENERGY$\|RESTART$\)')
  if [ "$nside" -gt 0 ] && [ "$ntab" = "$nnum" ]; then pass "s10 run: $ntab tables, $nside of them Micro-SPH side files"
  else fail "s10 run: $ntab tables for $nnum numeric files ($nside side files)"; fi
  "$C" --unpack "$w/s10.h5" "$w/s10.out" > /dev/null 2>&1 && diff -r "$w/s10" "$w/s10.out" > /dev/null \
    && pass "s10 run: unpack byte-identical" || fail "s10 run: unpack differs"
else
  fail "s10 reference archive missing: $ref"
fi
exit 0
