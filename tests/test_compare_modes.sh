#!/usr/bin/env bash
# msph-compare (issue 3): exact, --ulp, --abs/--rel, --periodic-x, the
# report (file, row, column, values, first difference) and --json, on
# copies of ../shared/sphysics-ref folders with values changed on purpose.
set -u
. "$(dirname "$0")/tools/common.sh"
C=$BIN/msph-compare
if [ ! -x "$C" ]; then fail "compare_modes: $C not built (make)"; exit 0; fi
if [ ! -d "$REF/V1_dambreak_wendland_mls" ]; then skip "compare_modes: $REF not found"; exit 0; fi
V1=$REF/V1_dambreak_wendland_mls
V2=$REF/V2_dambreak_cubic_nofilter_double
V6=$REF/V6_periodic_symplectic_double
w=$(tmpdir); trap 'rm -rf "$w"' EXIT

# bump FILE ROW COL STEPS: the value at ROW (1-based), COL (0-based) of a
# 7E16.8 file moved by STEPS float ULPs, printed back as E16.8; the new
# 8-digit text must denote exactly that float (the script picks the next
# row where it does) -- prints the row used
bump() {
  python3 - "$@" <<'EOF'
import struct, sys
path, row, col, steps = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
f32 = lambda x: struct.unpack('f', struct.pack('f', x))[0]
def step(x, k):
    b = struct.unpack('i', struct.pack('f', x))[0]
    return struct.unpack('f', struct.pack('i', b + k if x > 0 else b - k))[0]
def e16(v):
    if v == 0: return '  0.00000000E+00'
    s = '%.7e' % abs(v); d = s[0] + s[2:9]; e = int(s[10:]) + 1
    return '%16s' % (('-' if v < 0 else '') + '0.' + d + 'E%+03d' % e)
lines = open(path).read().split('\n')
for r in range(row - 1, len(lines) - 1):
    f = [lines[r][i*16:(i+1)*16] for i in range(7)]
    v = float(f[col])
    if v == 0: continue
    n = step(f32(v), steps); t = e16(n)
    if f32(float(t)) == n and t != f[col]:
        f[col] = t; lines[r] = ''.join(f)
        open(path, 'w').write('\n'.join(lines)); print(r + 1); break
EOF
}

# -- a copy agrees, in every mode
cp -r "$V1" "$w/v1"; chmod -R u+w "$w/v1"
expect 0 "copy of V1 agrees (exact)" "$C" "$V1" "$w/v1"
has "verdict line names the mode and the count" "AGREE (exact): 31 files compared"
[ "$(echo "$OUT" | tail -1 | cut -c1-5)" = "AGREE" ] && pass "the last line is the verdict" || fail "the last line is not the verdict: $(echo "$OUT" | tail -1)"
expect 0 "copy of V1 agrees (--ulp 0)" "$C" --ulp 0 "$V1" "$w/v1"
expect 0 "copy of V1 agrees (--envelope)" "$C" --envelope "$V1/envelope.txt" "$V1" "$w/v1"

# -- one value one single-precision ULP away
row=$(bump "$w/v1/PART_0003" 1000 4 1)
[ -n "$row" ] || fail "could not make a one-ULP change"
expect 1 "1-ULP change fails exact" "$C" "$V1" "$w/v1"
has "report names the first differing file" "first difference: PART_0003 (row $row, column rho)"
has "verdict names the first differing file" "DIFFER (exact): 1 of 31 files differ, first PART_0003"
has "the column table shows a ULP distance of 1" "rho      1.000000e-04          1"
expect 0 "1-ULP change passes --ulp 1" "$C" --ulp 1 "$V1" "$w/v1"
expect 1 "1-ULP change fails --ulp 0" "$C" --ulp 0 "$V1" "$w/v1"
has "--ulp 0 verdict" "DIFFER (--ulp 0): 1 of 31 files differ, first PART_0003"
expect 0 "1-ULP change passes --abs rho=1e-4" "$C" --abs rho=1e-4 "$V1" "$w/v1"
expect 1 "1-ULP change fails --abs rho=5e-5" "$C" --abs rho=5e-5 "$V1" "$w/v1"
expect 0 "1-ULP change passes --rel rho=1e-7" "$C" --rel rho=1e-7 "$V1" "$w/v1"
expect 1 "1-ULP change fails --abs x=1 (other column)" "$C" --abs x=1 "$V1" "$w/v1"

# two ULPs, in an earlier frame too: the first difference in step order
row2=$(bump "$w/v1/PART_0001" 2000 2 2)
expect 1 "2-ULP change fails --ulp 1" "$C" --ulp 1 "$V1" "$w/v1"
has "first difference is the earlier frame" "first difference: PART_0001 (row $row2, column u)"
expect 0 "2-ULP change passes --ulp 2" "$C" --ulp 2 "$V1" "$w/v1"

# -- JSON: parses, carries the verdict, the worst row and the values
"$C" --json "$V1" "$w/v1" > "$w/out.json" 2> "$w/err"; rc=$?
[ $rc -eq 1 ] && pass "--json keeps the exit status" || fail "--json exit $rc, expected 1"
if python3 - "$w/out.json" "$row" <<'EOF'
import json, sys
d = json.load(open(sys.argv[1])); row = int(sys.argv[2])
assert d["verdict"] == "DIFFER" and d["exit_status"] == 1, d["verdict"]
assert d["first_difference"]["file"] == "PART_0001", d["first_difference"]
f = [x for x in d["files"] if x["name"] == "PART_0003"][0]
rho = [c for c in f["columns"] if c["name"] == "rho"][0]
assert rho["max_ulp"] == 1 and rho["worst_row"] == row and rho["n_bad"] == 1, rho
assert rho["worst_ref"] != rho["worst_test"]
assert d["summary"].startswith("DIFFER (exact): 2 of 31 files differ")
EOF
then pass "--json parses and reports file, row, ULPs and values"; else fail "--json output wrong: $(head -c 300 "$w/out.json")"; fi
"$C" --json "$V1" "$V1" | python3 -c 'import json,sys; d=json.load(sys.stdin); assert d["verdict"]=="AGREE"' \
  && pass "--json of an agreeing comparison parses" || fail "--json of an agreeing comparison"
"$C" --json "$V1" "$w/nonexistent" 2>/dev/null | python3 -c 'import json,sys; d=json.load(sys.stdin); assert d["exit_status"]==2' \
  && pass "--json of an unusable input parses" || fail "--json of an unusable input"

# -- single files, and a single file against a folder
expect 1 "file vs file differs" "$C" "$V1/PART_0003" "$w/v1/PART_0003"
expect 0 "file vs file --ulp 1 agrees" "$C" --ulp 1 "$V1/PART_0003" "$w/v1/PART_0003"
expect 1 "file vs folder compares the same-named file" "$C" "$V1/PART_0003" "$w/v1"
expect 0 "--only selects files" "$C" --only 'PART_000[5-9]' "$V1" "$w/v1"
has "--only count" "AGREE (exact): 5 files compared"
expect 0 "--skip leaves files out" "$C" --skip 'PART_000[13]' "$V1" "$w/v1"

# -- double XZ (V2, from deck.txt): x, z in double ULPs, the rest in float
cp -r "$V2" "$w/v2"; chmod -R u+w "$w/v2"
bump "$w/v2/PART_0004" 3000 0 1 > /dev/null
expect 1 "double run: a 1-float-ULP change of x is many double ULPs" "$C" --ulp 1 "$V2" "$w/v2"
has "double run: report says double ULPs" "(double ULPs)"
expect 0 "double run: --xz does not override the folder" "$C" --ulp 1 --xz 4 --skip PART_0004 "$V2" "$w/v2"
cp "$V2/PART_0004" "$w/v2/PART_0004"
bump "$w/v2/PART_0004" 3000 5 1 > /dev/null
expect 0 "double run: a 1-ULP change of p passes --ulp 1" "$C" --ulp 1 "$V2" "$w/v2"
mkdir "$w/single"; cp "$V2/PART_0004" "$w/single/"; cp "$w/v2/PART_0004" "$w/single/T"
bump "$w/single/T" 10 0 1 > /dev/null
expect 0 "no precision info, --xz 4: x in float ULPs" "$C" --ulp 1 --xz 4 "$w/single/PART_0004" "$w/single/T"
expect 1 "no precision info, --xz 8: x in double ULPs" "$C" --ulp 1 --xz 8 "$w/single/PART_0004" "$w/single/T"

# -- --periodic-x: a particle moved by exactly L (V6, x periodic, L = 2)
mkdir "$w/v6"; cp "$V6/PART_0005" "$V6/deck.txt" "$w/v6/"; chmod u+w "$w/v6"/*
awk 'NR==25 && substr($0,1,16)=="  0.50000000E+00" {$0="  0.25000000E+01" substr($0,17)} {print}' "$V6/PART_0005" > "$w/v6/PART_0005"
cmp -s "$V6/PART_0005" "$w/v6/PART_0005" && fail "periodic: no particle moved"
expect 1 "periodic: moved by L differs without --periodic-x" "$C" --ulp 1 "$V6/PART_0005" "$w/v6/PART_0005"
expect 0 "periodic: moved by L agrees with --periodic-x 2" "$C" --periodic-x 2 "$V6/PART_0005" "$w/v6/PART_0005"
expect 1 "periodic: moved by L differs with --periodic-x 3" "$C" --periodic-x 3 "$V6/PART_0005" "$w/v6/PART_0005"

# -- signed zero: other bytes, same number
sed '1s/^  0.00000000E+00/ -0.00000000E+00/' "$V1/PART_0002" > "$w/v1/PART_0002"
expect 1 "-0 for 0 differs exactly" "$C" --only PART_0002 "$V1" "$w/v1"
has "exact report says the numbers are the same" "every number is the same at its production precision"
expect 0 "-0 for 0 agrees with --ulp 0" "$C" --ulp 0 --only PART_0002 "$V1" "$w/v1"
cp "$V1/PART_0002" "$w/v1/PART_0002"

# -- text-only differences: bytes files always exactly, numbers numerically
printf '\n' >> "$w/v1/gate"
expect 1 "a side file (gate) is compared as bytes in --ulp mode" "$C" --ulp 5 --only gate "$V1" "$w/v1"
has "bytes report gives the line" "first difference: gate (line 2)"
sed 's/^ *//' "$V1/INDAT" > "$w/v1/INDAT"
expect 1 "INDAT with other spacing differs exactly" "$C" --only INDAT "$V1" "$w/v1"
expect 0 "INDAT with other spacing agrees numerically" "$C" --ulp 0 --only INDAT "$V1" "$w/v1"
exit 0
