#!/bin/sh
# Bad-deck tests of the legacy_f generator: every case must stop with a
# non-zero exit status, a message "SPHYSICSgen_2D: <stdin> line N: <item>:"
# naming the expected line and item, no gfortran run-time error text, and
# leave the run folder untouched (a pre-existing INDAT unchanged, no new
# file).  Two positive controls check that CRLF line ends and r*c repeat
# counts are accepted.
REPO=$(cd "$(dirname "$0")/.." && pwd)
[ -x "$REPO/build/bin/SPHYSICSgen_2D" ] || { echo "FAIL: build/bin/SPHYSICSgen_2D missing (run make)"; exit 1; }
GEN="$REPO/build/bin/SPHYSICSgen_2D"
TMP=$(mktemp -d "${TMPDIR:-/tmp}/gen_bad.XXXXXX") || exit 1
trap 'rm -rf "$TMP"' EXIT INT TERM

# dam-break deck (the Case1 answers), one answer per line
cp "$REPO/tests/gen/good_deck.txt" "$TMP/good.txt"

npass=0
nfail=0
# check NAME LINE ITEM : runs $TMP/deck.txt in a folder holding an INDAT
check() {
    name=$1; line=$2; item=$3
    run="$TMP/run_$name"
    mkdir -p "$run"
    echo "pre-existing INDAT" > "$run/INDAT"
    (cd "$run" && "$GEN" < "$TMP/deck.txt" > "$TMP/out.txt" 2> "$TMP/err.txt")
    rc=$?
    msg=$(cat "$TMP/err.txt")
    why=""
    [ "$rc" -ne 0 ] || why="$why exit status 0;"
    case "$msg" in
        *"SPHYSICSgen_2D: <stdin> line $line: $item"*) ;;
        *) why="$why message does not name line $line / '$item';" ;;
    esac
    if grep -qi "runtime error" "$TMP/out.txt" "$TMP/err.txt"; then
        why="$why gfortran run-time error text;"
    fi
    [ "$(cat "$run/INDAT")" = "pre-existing INDAT" ] || why="$why INDAT changed;"
    [ "$(ls "$run")" = "INDAT" ] || why="$why files written: $(ls "$run" | tr '\n' ' ');"
    if [ -z "$why" ]; then
        echo "PASS: $name -> $msg"
        npass=$((npass+1))
    else
        echo "FAIL: $name:$why (rc=$rc) $msg"
        nfail=$((nfail+1))
    fi
}

. "$REPO/tests/gen/bad_deck_cases.sh"
# the legacy particle limits (msph gen has none)
setline 18 0.005,0.005 > "$TMP/deck.txt";              check np_limit 29 "fill region 1"
setline 18 0.001,0.001 > "$TMP/deck.txt";              check nb_limit 18 "box size and particle spacing"

# positive controls: CRLF line ends and repeat counts give the same IPART
ok() {
    name=$1
    run="$TMP/ok_$name"
    mkdir -p "$run"
    if (cd "$run" && "$GEN" < "$TMP/deck.txt" > /dev/null 2> "$TMP/err.txt"); then
        if [ -n "$2" ] && ! cmp -s "$run/IPART" "$2/IPART"; then
            echo "FAIL: $name: IPART differs from the LF deck's"
            nfail=$((nfail+1))
        else
            echo "PASS: $name accepted"
            npass=$((npass+1))
        fi
    else
        echo "FAIL: $name rejected: $(cat "$TMP/err.txt")"
        nfail=$((nfail+1))
    fi
}
cp "$TMP/good.txt" "$TMP/deck.txt";                    ok lf_deck
sed 's/$/\r/' "$TMP/good.txt" > "$TMP/deck.txt";       ok crlf_deck "$TMP/ok_lf_deck"
setline 20 '3*0' | awk 'NR==17 { sub(/^[^ \t]*/, "2*4.0") } { print }' \
    > "$TMP/deck.txt"
                                                       ok repeat_counts "$TMP/ok_lf_deck"

echo "generator bad-input tests: $npass passed, $nfail failed"
[ "$nfail" -eq 0 ]
