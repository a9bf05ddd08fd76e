#!/usr/bin/env bash
# msph-compare exit status (issue 3): 1 for a missing frame and a
# different number of rows; 2, with a message naming the file and line,
# for a cut-off last line, an unparsable number, a file that is not in the
# legacy layout, a path that does not exist, a damaged archive and bad
# options.  Never a crash, never a silent "agree".
set -u
. "$(dirname "$0")/tools/common.sh"
C=$BIN/msph-compare
if [ ! -x "$C" ]; then fail "compare_badinput: $C not built (make)"; exit 0; fi
if [ ! -d "$REF/V1_dambreak_wendland_mls" ]; then skip "compare_badinput: $REF not found"; exit 0; fi
V1=$REF/V1_dambreak_wendland_mls
w=$(tmpdir); trap 'rm -rf "$w"' EXIT

fresh() { rm -rf "$w/t"; cp -r "$V1" "$w/t"; chmod -R u+w "$w/t"; }

fresh; rm "$w/t/PART_0007"
expect 1 "missing frame: exit 1" "$C" "$V1" "$w/t"
has "missing frame is named" "MISSING  PART_0007"
has "missing frame is the first difference" "first difference: PART_0007 (missing in TEST)"
expect 1 "missing frame: exit 1 in --ulp mode too" "$C" --ulp 100 "$V1" "$w/t"
fresh; rm "$w/t/DT"
expect 1 "missing DT: exit 1" "$C" --ulp 1 "$V1" "$w/t"
fresh; rm -r "$w/t/dumps"
expect 1 "missing sub-folder: exit 1" "$C" "$V1" "$w/t"
expect 0 "missing sub-folder skipped: exit 0" "$C" --skip 'dumps/*' "$V1" "$w/t"

fresh; head -n 5000 "$V1/PART_0004" > "$w/t/PART_0004"
expect 1 "truncated frame (whole lines): exit 1" "$C" --ulp 1 "$V1" "$w/t"
has "row counts are reported" "REF has 5123 rows, TEST 5000"
fresh; head -n 9 "$V1/DT" > "$w/t/DT"
expect 1 "DT with a row less: exit 1" "$C" --ulp 1 --only DT "$V1" "$w/t"
fresh; head -c 300000 "$V1/PART_0004" > "$w/t/PART_0004"
expect 2 "frame cut in the middle of a line: exit 2" "$C" "$V1" "$w/t"
has "cut-off line: message names file and line" "t/PART_0004 line 2655: incomplete last line"
expect 2 "frame cut in the middle of a line: exit 2 in --ulp mode" "$C" --ulp 1 "$V1" "$w/t"
fresh; head -c 300000 "$V1/PART_0004" > "$w/t/PART_0004"; echo >> "$w/t/PART_0004"
expect 2 "short last line: exit 2" "$C" "$V1" "$w/t"
has "short line: message names file and line" "t/PART_0004 line 2655: 6 numbers where a part file has 7 per line"

fresh; sed -i '17s/0.10/0.1x/' "$w/t/PART_0002"
expect 2 "unparsable number: exit 2" "$C" "$V1" "$w/t"
has "unparsable number: message names file and line" "t/PART_0002 line 17: '0.1x"
has "unparsable number: the verdict says so" "ERROR (exact): 1 of 31 files cannot be used, first PART_0002"
sed -i '17s/0.1x/0.10/' "$w/t/PART_0002"; sed -i '3s/E+00/E+0Q/' "$w/t/ENERGY"
expect 2 "unparsable number in ENERGY: exit 2" "$C" --ulp 3 "$V1" "$w/t"
has "ENERGY: message names file and line" "t/ENERGY line 3:"
fresh; sed -i '5s/.*/   1.0   2.0/' "$w/t/DT"
expect 2 "DT row with two numbers: exit 2" "$C" "$V1" "$w/t"
has "DT: message names file and line" "t/DT line 5: 2 numbers where a dt file has 4"
fresh; sed -i '30s/.*/  abc/' "$w/t/INDAT"
expect 2 "INDAT with a word: exit 2" "$C" "$V1" "$w/t"
has "INDAT: message names file and line" "t/INDAT line 30: 'abc' is not a number"
fresh; cp "$V1/deck.txt" "$w/t/RESTART"
expect 2 "RESTART that is not one: exit 2" "$C" "$V1/RESTART" "$w/t/RESTART"
fresh; head -c 2000 /dev/urandom > "$w/t/EPART"
expect 2 "binary garbage in EPART: exit 2" "$C" "$V1" "$w/t"
has "the other files are still compared and reported" "agree    PART_0009"
# an unusable file in REF is an error too, even if TEST has the same bytes
expect 2 "the same malformed file on both sides: exit 2" "$C" "$w/t/EPART" "$w/t/EPART"

expect 2 "nonexistent TEST: exit 2" "$C" "$V1" "$w/nonexistent"
has "nonexistent: message names the path" "$w/nonexistent: no such file or folder"
expect 2 "nonexistent REF: exit 2" "$C" "$w/nonexistent" "$V1"
mkdir "$w/empty"
expect 2 "empty REF folder: exit 2 (nothing compared)" "$C" "$w/empty" "$V1"
expect 2 "folder vs a file it does not have: exit 2" "$C" "$w/empty" "$V1/PART_0001"
mkdir "$w/noread"; cp "$V1/PART_0001" "$w/noread/"; chmod 000 "$w/noread/PART_0001"
if [ "$(id -u)" != 0 ]; then
  expect 2 "unreadable file: exit 2" "$C" "$V1/PART_0001" "$w/noread/PART_0001"
fi
chmod 644 "$w/noread/PART_0001"
printf 'not an archive' > "$w/fake.h5"
expect 2 "REF folder without the single TEST file: exit 2" "$C" "$V1" "$w/fake.h5"
expect 1 "single REF file missing in the TEST folder: exit 1" "$C" "$w/fake.h5" "$V1"
head -c 4096 /dev/urandom > "$w/junk"; "$C" --pack "$V1" "$w/a.h5" > /dev/null
head -c 20000 "$w/a.h5" > "$w/cut.h5"
expect 2 "a truncated archive: exit 2" "$C" "$V1" "$w/cut.h5"
expect 2 "--unpack of a truncated archive: exit 2" "$C" --unpack "$w/cut.h5" "$w/out"
expect 2 "--pack of a nonexistent folder: exit 2" "$C" --pack "$w/nonexistent" "$w/b.h5"
expect 2 "--list of a non-archive: exit 2" "$C" --list "$w/junk"

expect 2 "bad option value (--ulp x): exit 2" "$C" --ulp x "$V1" "$V1"
expect 2 "negative --ulp: exit 2" "$C" --ulp -1 "$V1" "$V1"
expect 2 "unknown column (--abs q=1): exit 2" "$C" --abs q=1 "$V1" "$V1"
expect 2 "unknown option: exit 2" "$C" --frobnicate "$V1" "$V1"
expect 2 "--factor without --envelope: exit 2" "$C" --factor 2 "$V1" "$V1"
expect 2 "--periodic-x 0: exit 2" "$C" --periodic-x 0 "$V1" "$V1"
expect 2 "one argument only: exit 2" "$C" "$V1"
exit 0
