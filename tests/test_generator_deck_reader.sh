#!/bin/sh
# Differential test of the generator's deck reader (legacy_f/gen/deck_read.f)
# against gfortran's own list-directed READ from standard input: for each
# input, five reads (I / R,I / D,D / R,R,R / I,I,I) must give the same bits,
# or fail at the same read (the reader refuses null values, an early '/' and
# non-finite reals, which the native side reports as failures too).
REPO=$(cd "$(dirname "$0")/.." && pwd)
FC=${FC:-gfortran}
B="$REPO/build/gen-test"
S="$REPO/legacy_f/gen"
mkdir -p "$B"
$FC -O0 -o "$B/deck_native" "$REPO/tests/gen/deck_native.f90" || exit 1
(cd "$REPO" && $FC -O2 -ffp-contract=off -Wall -Wno-unused-dummy-argument \
    -I legacy_f/gen -o "$B/deck_mine" tests/gen/deck_mine.f \
    "$S/deck_read.f" "$S/deck_conv.f" "$S/deck_nextline.f" "$S/gen_fail.f" \
    "$S/fmt_int.f" "$S/fmt_real.f" "$S/gen_init.f") || exit 1
GOOD='0.3 2\n0.03,0.03\n1.0 2.0 3.0\n1,2,3\n'
npass=0
nfail=0
one() {
    printf -- "$1" > "$B/in.txt"
    a=$("$B/deck_native" < "$B/in.txt" 2>/dev/null)
    b=$("$B/deck_mine" < "$B/in.txt" 2>/dev/null); rc=$?
    b=$(printf '%s\n' "$b" | grep '^R')
    k=$(printf '%s\n' "$a" | sed -n 's/^ERR //p')
    if [ -n "$k" ]; then
        want=$(printf '%s\n' "$a" | grep -v '^ERR')
        nb=$(printf '%s\n' "$b" | grep -c '^R')
        [ "$rc" -ne 0 ] && [ "$b" = "$want" ] && [ "$nb" -eq $((k-1)) ]
    else
        [ "$rc" -eq 0 ] && [ "$b" = "$a" ]
    fi
    if [ $? -eq 0 ]; then
        npass=$((npass+1))
    else
        nfail=$((nfail+1))
        echo "FAIL: input '$1': native [$a] reader [$b] rc=$rc"
    fi
}
# first answer variations, followed by valid answers for the other reads
for first in '5' ' 5' '5 comment' '5\tcomment' '5,' '5 ,' '5;' '5/' '5 /' \
    '5\r' '\r5' '\n5' '\n\n5' '\t\n5' '\r\n5' ',5' ' ,5' ';5' '\n,5' '\n;5' \
    '\n,,5' '\n,\n5' '\n,\n,5' '\n/5' '\n/ 5' '\n/,5' '\n/5x' '/' '\n/' \
    '1*5' '01*5' '2*5' '0*5' '-2*5' '2*' '2*,5' '2*3*4' '*5' '5.' '5.0' \
    '1e2' 'five' '5x' "'5'" '+5' '-5' '99999999999' '2147483647' '5\000' \
    '5\f' '5\v' '1 x' ; do
    one "$first\n$GOOD"
done
# two-value reads: nulls, continuation lines, repeat counts, mixed types
P='5\n'
for second in '0.3 2' '0.3,2' '0.3;2' '0.3\n2' '0.3,\n2' '0.3 ,\n 2' '0.3\n,2' \
    '0.3\n\n,2' '0.3,\n,2' '0.3,,2' '0.3;;2' '0.3,;2' '0.3\n;2' '0.3\r;2' \
    '0.3\r,,2' '0.3\n/2' '0.3\n/2*2' '0.3,\n/2' '0.3\n,/2' '0.3\n//2' \
    '0.3 /' '0.3/2' '2*3' '0.3 2*2' '1*0.3 2' '0.3 text' '0.3\ntext' \
    '1+2 2' '1q2 2' '.5 2' '1d400 2' 'nan 2' 'inf 2' '1e-50 2' \
    '1.00000005960464477539062500001 2' '0.3 2.0' '0.3 2e0' ; do
    one "$P$second\n0.03,0.03\n1.0 2.0 3.0\n1,2,3\n"
done
# double-precision pair and triples
for rest in '2.5d-2,2.5D-2\n1 2 3\n1 2 3' '2*0.03\n3*1.5\n3*7' \
    '0.03 0.03\n1 2\n3\n1\n2\n3' '0.03\n\n0.03\n1,2,3\n1,,3' \
    '0.03,0.03\n1.0 2.0 3.0\n1 2 3 /' '0.03,0.03\n1.0 2.0 3.0\n1 2\n/3' \
    '0.03,0.03\n1.0 2.0 3.0\n3*1' '0.03,0.03\n1.0 2.0 3.0\n2*1 2*2' ; do
    one "5\n0.3 2\n$rest\n"
done
echo "deck reader vs gfortran READ: $npass passed, $nfail failed"
[ "$nfail" -eq 0 ]
