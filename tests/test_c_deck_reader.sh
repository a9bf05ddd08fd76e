#!/usr/bin/env bash
# Differential test of the C list-directed reader (compat/io/list_directed.c)
# in the way tests/test_generator_deck_reader.sh tests the Fortran one:
#  1. five reads (I / R,I / D,D / R,R,R / I,I,I) on tricky inputs, against
#     gfortran's own list-directed READ (tests/gen/deck_native.f90): the
#     same bits, or a failure at the same read;
#  2. the same inputs against legacy_f's reader (tests/gen/deck_mine.f):
#     the same results and, on error, the same message (line, item,
#     wording);
#  3. the conversion of single values (ld_conv_int/real4/real8) against
#     gfortran's internal list-directed READ, on edge cases and on a few
#     thousand generated values.
# One PASS/FAIL line per part; the failing inputs are listed.
set -u
. "$(dirname "$0")/tools/common.sh"
B=$REPO/build/c-deck-test
S=$REPO/legacy_f/gen
mkdir -p "$B"
# the drivers are built by make (tests/unit/unit.mk)
U=$REPO/build/tests
for p in ref/deck_native ref/tok_native ref/deck_mine deck_c; do
  [ -x "$U/$p" ] || { fail "c_deck_reader: $p not built (run make unit-tests)"; exit 1; }
done

GOOD='0.3 2\n0.03,0.03\n1.0 2.0 3.0\n1,2,3\n'
nnat=0; nmine=0; nbad=0
# one INPUT [legacy]: the checks above; with "legacy" only check 2 (inputs
# on which legacy_f deliberately or knowingly differs from gfortran)
one() {
  printf -- "$1" > "$B/in.txt"
  local a b m rc rcm k want nb ec em ok
  { a=$("$U/ref/deck_native" < "$B/in.txt"); } 2>/dev/null
  b=$("$U/deck_c" "$B/in.txt" 2> "$B/err_c.txt"); rc=$?
  m=$("$U/ref/deck_mine" < "$B/in.txt" 2> "$B/err_m.txt"); rcm=$?
  m=${m%%$'\n' *}   # the R lines (the stop notice starts with a blank line)
  m=${m%$'\n'}; [ "${m:0:1}" = R ] || m=""
  # 1. against gfortran's READ
  ok=0
  [ "${2:-}" = legacy ] && a=legacy
  case $a in
    legacy) ok=1; nnat=$((nnat - 1)) ;;
    *ERR*)
      k=${a##*ERR }; want=${a%ERR*}; want=${want%$'\n'}
      nb=0; [ -n "$b" ] && nb=$(( $(printf '%s\n' "$b" | wc -l) ))
      [ "$rc" -ne 0 ] && [ "$b" = "$want" ] && [ "$nb" -eq $((k-1)) ] && ok=1 ;;
    *) [ "$rc" -eq 0 ] && [ "$b" = "$a" ] && ok=1 ;;
  esac
  if [ $ok = 1 ]; then nnat=$((nnat + 1))
  else echo "  native: input '$1': native [$a] C [$b] rc=$rc"; nbad=$((nbad + 1)); fi
  # 2. against legacy_f's reader, messages included
  { ec=$(<"$B/err_c.txt"); em=$(<"$B/err_m.txt"); } 2>/dev/null  # (NULs dropped)
  if [ "$b" = "$m" ] && [ "$ec" = "$em" ] && [ $((rc != 0)) = $((rcm != 0)) ]; then
    nmine=$((nmine + 1))
  else
    echo "  legacy_f: input '$1': Fortran [$m] [$em] rc=$rcm, C [$b] [$ec] rc=$rc"; nbad=$((nbad + 1))
  fi
}
# first answer variations (those of test_generator_deck_reader.sh, then more)
for first in '5' ' 5' '5 comment' '5\tcomment' '5,' '5 ,' '5;' '5/' '5 /' \
    '5\r' '\r5' '\n5' '\n\n5' '\t\n5' '\r\n5' ',5' ' ,5' ';5' '\n,5' '\n;5' \
    '\n,,5' '\n,\n5' '\n,\n,5' '\n/5' '\n/ 5' '\n/,5' '\n/5x' '/' '\n/' \
    '1*5' '01*5' '2*5' '0*5' '-2*5' '2*' '2*,5' '2*3*4' '*5' '5.' '5.0' \
    '1e2' 'five' '5x' "'5'" '+5' '-5' '99999999999' '2147483647' '5\000' \
    '5\f' '5\v' '1 x' \
    '-2147483648' '2147483648' '-2147483649' '-0' '+0' '007' \
    '1234567890*5' '200000000*5' '12*' '5\r\r' '\r\n\r\n5' ';\n5' '\n;\n5' ',\n,\n5' \
    '\n\n,5' '\n,\n\n,5' '5 6 7' '5,6,7' '5;;' '5,,' '5//' '\n//5' '\n/;5' \
    '\n/\t5' '\n /5' '\t/5' '\n/5/' '5\001' '+' '-' '1_4' '0x10' '1e' \
    'inf' 'nan' '\n\n\n\n5' '5!' '!5'; do
  one "$first\n$GOOD"
done
# legacy_f accepts repeat counts above gfortran's limit (200000000; the
# copies beyond the values of the read are ignored anyway)
one "999999999*5\n$GOOD" legacy
one "200000001*5\n$GOOD" legacy
# two-value reads: nulls, continuation lines, repeat counts, mixed types
P='5\n'
for second in '0.3 2' '0.3,2' '0.3;2' '0.3\n2' '0.3,\n2' '0.3 ,\n 2' '0.3\n,2' \
    '0.3\n\n,2' '0.3,\n,2' '0.3,,2' '0.3;;2' '0.3,;2' '0.3\n;2' '0.3\r;2' \
    '0.3\r,,2' '0.3\n/2' '0.3\n/2*2' '0.3,\n/2' '0.3\n,/2' '0.3\n//2' \
    '0.3 /' '0.3/2' '2*3' '0.3 2*2' '1*0.3 2' '0.3 text' '0.3\ntext' \
    '1+2 2' '1q2 2' '.5 2' '1d400 2' 'nan 2' 'inf 2' '1e-50 2' \
    '1.00000005960464477539062500001 2' '0.3 2.0' '0.3 2e0' \
    '-0.0 2' '-0 2' '1.5-3 2' '1.5e+3 2' '.e5 2' '. 2' '+. 2' '-.5 2' \
    '1e 2' '1e+ 2' '1.5.3 2' '1Q2 2' '1D2 2' 'Infinity 2' '-inf 2' \
    'nan(x) 2' '3.4028235e38 2' '3.4028236e38 2' '1e-46 2' '1.4e-45 2' \
    '0.3\n\n\n2' '0.3\r\n2' '0.3\t2' '0.3\n 2 text' '0.3\n,\n2' \
    '0.3,\n\n,2' '0.3 ,, 2' '1*0.3,1*2' '0.3 1*2' '0.3 2*' '0.3\n2*' ; do
  one "$P$second\n0.03,0.03\n1.0 2.0 3.0\n1,2,3\n"
done
# double-precision pair and triples
for rest in '2.5d-2,2.5D-2\n1 2 3\n1 2 3' '2*0.03\n3*1.5\n3*7' \
    '0.03 0.03\n1 2\n3\n1\n2\n3' '0.03\n\n0.03\n1,2,3\n1,,3' \
    '0.03,0.03\n1.0 2.0 3.0\n1 2 3 /' '0.03,0.03\n1.0 2.0 3.0\n1 2\n/3' \
    '0.03,0.03\n1.0 2.0 3.0\n3*1' '0.03,0.03\n1.0 2.0 3.0\n2*1 2*2' \
    '0.1,0.2\n1.0 2.0 3.0\n1 2 3' '1e308,1e-308\n1 2 3\n1 2 3' \
    '1e309,1\n1 2 3\n1 2 3' '4.9e-324,-0.0\n1 2 3\n1 2 3' \
    '0.03,0.03\n3*\n1 2 3' '0.03,0.03\n1 2*\n1 2 3' '0.03,0.03\n1 2 3\n1 2' \
    '0.03,0.03\n1 2 3\n1 2 3.0' '0.03,0.03\n1 2 3\n3*1.0' \
    '0.03,0.03\n1 2 3\n1;2;3' '0.03,0.03\n1 2 3\n1\n\n2\n\n3' \
    '0.03 ,0.03\n1 2 3\n1 2 3' '0.03,\n0.03\n1 2 3\n1 2 3' \
    '0.03,0.03\n1 2 3\n1 2 3\n' '0.03,0.03\n1 2 3\n1 2 3/' \
    '0.03,0.03\n1 2 3\n1 2 3,' '0.03,0.03\n1 2 3\n1 2 3 4 5' ; do
  one "5\n0.3 2\n$rest\n"
done
# end of input in the middle of the reads, no final line feed
for tail in '5' '5\n0.3' '5\n0.3 2\n0.03,0.03\n1 2 3\n1 2 3' \
    '5\n0.3 2\n0.03,0.03\n1 2 3\n1 2' '5\n0.3\r2' '5\r0.3 2\r' ''; do
  one "$tail"
done
# a '/' as the very last bytes, no final line feed: accepted by legacy_f
# (docs/decks.md 3), an end-of-file error for gfortran
one '5\n0.3 2\n0.03,0.03\n1 2 3\n1 2 3/' legacy
# generated inputs: random fragments (values, separators, line ends)
awk 'BEGIN {
  srand(20240611);
  n = split("5|0.3|2|-7|1e2|2.5d-1|.5|3*1|2*0.5|1*|2*|,|;|/|,,| |\t|\\r|\\n|\\n|\\n|x|1.0|+4|0|9*9", f, "|");
  for (i = 0; i < 300; i++) {
    s = ""; m = 4 + int(rand() * 14);
    for (j = 0; j < m; j++) s = s f[1 + int(rand() * n)] (rand() < 0.5 ? " " : "");
    print s "\\n0.3 2\\n0.03,0.03\\n1.0 2.0 3.0\\n1,2,3\\n";
  }
}' > "$B/random.txt"
while IFS= read -r line; do one "$line"; done < "$B/random.txt"
if [ $nbad -eq 0 ]; then
  pass "c_deck_reader vs gfortran READ: $nnat inputs, same results"
  pass "c_deck_reader vs legacy_f reader: $nmine inputs, same results and messages"
else
  fail "c_deck_reader: $nbad mismatches ($nnat / $nmine inputs agree with gfortran / legacy_f)"
fi

# 3. single values against gfortran's internal READ
{
  printf '%s\n' 5 +5 -5 -0 -0.0 0 2147483647 2147483648 -2147483648 \
    -2147483649 99999999999 007 5. .5 . +. -. -.5 +.5e1 .e5 1e5 1E5 1d5 \
    1D5 1q5 1Q5 1e 1e+ 1e- 1+5 1-5 1.5+3 1.5-3 1.5e+3 1.5e-3 1.5.3 1..5 \
    e5 d5 + - ++5 +-5 5+ 5- 1e5.0 1e5e5 inf INF Inf infinity INFINITY \
    infinit infx +inf -inf -Infinity nan NaN -nan +nan 'nan()' 'nan(abc)' \
    'nan(abc' 'nan(a)b' 'nan(a-b)' 'nan(' 'nan())' 'nan(()' nanx na i n \
    1e39 1e-50 1d400 1e-400 3.4028235e38 3.4028236e38 \
    1.00000005960464477539062500001 0.1 0x1p3 1_4 1.0_8 "'5'" '"5"' '(1)' \
    5x x5 1e0005 1.e2 -.e2 00.00 '5!' '!5' '5&' \
    0.30000001192092895507812500000000001 \
    0.3000000119209289550781249999999999 \
    2.2250738585072011e-308 2.2250738585072012e-308 4.9406564584124654e-324 \
    1.7976931348623157e308 1.7976931348623158e308 1.7976931348623159e308
  awk 'BEGIN {
    srand(7);
    a = "0123456789.+-eEdDqQinfaNI()x"; d = "0123456789.+-eEdD"; na = length(a); nd = length(d);
    for (k = 0; k < 6000; k++) {
      L = 1 + int(rand() * 9); s = "";
      for (j = 0; j < L; j++)
        s = s (rand() < 0.5 ? substr(a, 1 + int(rand() * na), 1) : substr(d, 1 + int(rand() * nd), 1));
      print s;
    }
    for (k = 0; k < 2000; k++) {   # long decimal mantissas, all exponents
      s = int(rand() * 10) "." ; L = 5 + int(rand() * 30);
      for (j = 0; j < L; j++) s = s int(rand() * 10);
      print s "e" (int(rand() * 90) - 50);
    }
  }'
} > "$B/tokens.txt"
"$U/ref/tok_native" < "$B/tokens.txt" > "$B/tok_native.out"
"$U/deck_c" -t < "$B/tokens.txt" > "$B/tok_c.out"
ntok=$(wc -l < "$B/tokens.txt")
nd=$(paste -d'|' "$B/tokens.txt" "$B/tok_native.out" "$B/tok_c.out" | awk -F'|' '$2 != $3' | wc -l)
if [ "$nd" -eq 0 ] && [ "$(wc -l < "$B/tok_c.out")" -eq "$ntok" ]; then
  pass "c_deck_reader single values vs gfortran internal READ: $ntok values, same results"
else
  paste -d'|' "$B/tokens.txt" "$B/tok_native.out" "$B/tok_c.out" | awk -F'|' '$2 != $3' | head -20 | sed 's/^/  /'
  fail "c_deck_reader single values: $nd of $ntok differ"
fi
exit $FAILED
