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
cat > "$TMP/good.txt" <<'DECK'
0        start option
5        kernel (Wendland)
1        time stepping (predictor-corrector)
2        density filter (MLS)
30       filter period
0        kernel correction
1        viscosity (artificial)
0.3      alpha
0        vorticity output
1        equation of state (Tait)
2        h_SWL
10       sound-speed coefficient
2        boundary condition (Dalrymple)
15       ndt_DBCPerform
1        geometry (BOX)
2        lattice (BCC)
4.0,4.0  box size LX, LZ
0.03,0.03  spacing dx, dz
0        floor inclination
0,0,0    periodicity x, y, z
0        add wall
0        add obstacle
0        add wavemaker
0        add gate
0        add floating body
2        initial configuration (rectangular fill)
0        correct boundary pressure
0.03,1.  fill XMin, XMax
0.03,2.  fill ZMin, ZMax
0        fill another region
3.0,0.02   tmax, out
0.       first output time
0.0005,1.0,-1.0  detailed output
0.0001,1   dt, variable dt
0.2      CFL
0.92     h coefficient
0        Riemann solver
1        compiler
1        precision (single)
DECK

npass=0
nfail=0
# setline N TEXT: the good deck with the answer part of line N replaced
setline() {
    awk -v n="$1" -v t="$2" 'NR==n { sub(/^[^ \t]*/, t) } { print }' "$TMP/good.txt"
}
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

head -20 "$TMP/good.txt" > "$TMP/deck.txt";          check truncated_deck 21 "add interior wall"
: > "$TMP/deck.txt";                                   check empty_deck 1 "start option"
setline 2 five > "$TMP/deck.txt";                      check non_number 2 "kernel"
setline 2 5.0 > "$TMP/deck.txt";                       check decimal_in_integer 2 "kernel"
setline 26 2.0 > "$TMP/deck.txt";                      check decimal_in_integer2 26 "initial fluid configuration"
setline 3 4 > "$TMP/deck.txt";                         check beeman 3 "time-stepping scheme"
setline 3 7 > "$TMP/deck.txt";                         check scheme_7 3 "time-stepping scheme"
setline 25 1 > "$TMP/deck.txt";                        check floating_body 25 "add floating body"
setline 21 1 > "$TMP/deck.txt";                        check interior_wall 21 "add interior wall"
setline 22 1 > "$TMP/deck.txt";                        check obstacle 22 "add obstacle"
setline 15 2 > "$TMP/deck.txt";                        check geometry_2 15 "geometry"
setline 15 3 > "$TMP/deck.txt";                        check geometry_3 15 "geometry"
setline 18 -0.03,0.03 > "$TMP/deck.txt";               check negative_dx 18 "particle spacing"
setline 17 4.0,0 > "$TMP/deck.txt";                    check zero_box 17 "box size"
setline 20 0,2,0 > "$TMP/deck.txt";                    check periodic_flag_2 20 "periodicity flags"
setline 10 2 > "$TMP/deck.txt";                        check eos_ideal_gas 10 "equation of state"
setline 10 3 > "$TMP/deck.txt";                        check eos_morris 10 "equation of state"
setline 10 4 > "$TMP/deck.txt";                        check eos_4 10 "equation of state"
setline 6 2 > "$TMP/deck.txt";                         check kernel_correction 6 "kernel correction"
setline 37 1 > "$TMP/deck.txt";                        check riemann 37 "Riemann solver"
setline 39 3 > "$TMP/deck.txt";                        check precision_3 39 "position precision"
setline 2 4 > "$TMP/deck.txt";                         check kernel_4 2 "kernel"
setline 26 4 > "$TMP/deck.txt";                        check initial_config_4 26 "initial fluid configuration"
# Verlet: the period line is inserted after line 3, DBC period 15 on line 15
setline 3 2 | awk 'NR==3 { print; print "1   Verlet period"; next } { print }' \
    > "$TMP/deck.txt";                                 check verlet_dbc 15 "DBC update period"
setline 18 0.005,0.005 > "$TMP/deck.txt";              check np_limit 29 "fill region 1"
setline 18 0.001,0.001 > "$TMP/deck.txt";              check nb_limit 18 "box size and particle spacing"
setline 36 3.0 > "$TMP/deck.txt";                      check fifty_per_cell 36 "smoothing-length coefficient"
setline 17 4.0 > "$TMP/deck.txt";                      check comment_as_value 17 "box size"
setline 17 4.0,,4.0 > "$TMP/deck.txt";                 check null_value 17 "box size"
setline 17 4.0/ > "$TMP/deck.txt";                     check slash_early 17 "box size"
setline 34 2*0.0001 > "$TMP/deck.txt";                 check repeat_mixed_types 34 "initial dt"
setline 11 1e39 > "$TMP/deck.txt";                     check overflow_real 11 "maximum depth"
setline 28 1.0,0.03 > "$TMP/deck.txt";                 check fill_x_reversed 28 "fill region 1 XMin"
setline 19 95 > "$TMP/deck.txt";                       check floor_angle 19 "floor inclination"
setline 5 0 > "$TMP/deck.txt";                         check filter_period_0 5 "filter period"
# blank line before the last answer: the read continues, then end of input
awk 'NR==39 { print "" } { print }' "$TMP/good.txt" | head -39 > "$TMP/deck.txt"
check blank_line_then_eof 40 "position precision"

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
