#!/usr/bin/env bash
# Bad decks through the C generator (msph gen): the cases of
# tests/generator_badinput (tests/gen/bad_deck_cases.sh) and a few more.  Each
# must stop with a non-zero exit status and one message
#   msph: <deck path> line N: <item>: <what>
# naming the line and item that the Fortran generator names, with the same
# wording (the Fortran's "SPHYSICSgen_2D: <stdin> line N: ..." is run on
# the same deck and compared), no crash, nothing written into the folder
# and a pre-existing INDAT unchanged (where the Fortran refuses an option as
# "not supported by legacy_f" that the C generator implements, a SKIP when
# the C result is clean).  The legacy_f limits np < 100000 and
# nb < 12000 do not apply to msph gen: those two decks must generate.
# Then: a deck path that does not exist or is a folder, and output files
# that cannot be written (exit status 2).
set -u
. "$(dirname "$0")/tools/common.sh"
GEN=$BIN/SPHYSICSgen_2D
[ -x "$GEN" ] || GEN=$REPO/build/bin/SPHYSICSgen_2D
MSPH=${MSPH_GEN_BIN:-$BIN/msph}  # (another build, e.g. a sanitizer one)
for p in "$GEN" "$MSPH"; do
  [ -x "$p" ] || { fail "c_gen_badinput: $p missing (run make)"; exit 1; }
done
TMP=$(tmpdir) || exit 1
trap 'rm -rf "$TMP"' EXIT INT TERM

# dam-break deck (the Case1 answers), one answer per line
cp "$REPO/tests/gen/good_deck.txt" "$TMP/good.txt"

# check NAME LINE ITEM: msph gen on $TMP/deck.txt (copied to NAME.txt) in
# a folder holding an INDAT; the same deck through the Fortran generator
check() {
  local name=$1 line=$2 item=$3 run=$TMP/run_$1 frun=$TMP/frun_$1 why="" rc
  local deck=$TMP/$1.txt
  cp "$TMP/deck.txt" "$deck"
  mkdir -p "$run" "$frun"
  echo "pre-existing INDAT" > "$run/INDAT"
  (cd "$run" && "$MSPH" gen "$deck" > "$TMP/out.txt" 2> "$TMP/err.txt")
  rc=$?
  (cd "$frun" && "$GEN" < "$deck" > /dev/null 2> "$TMP/ferr.txt")
  local msg fmsg
  msg=$(cat "$TMP/err.txt")
  fmsg=$(cat "$TMP/ferr.txt")
  # an option that legacy_f refuses as not supported but the C generator
  # implements (issue 12: walls, obstacles, BEACH): the shifted deck must
  # still give a clean result -- no crash, and when refused one message
  # naming a deck line and nothing written (SKIP "C generator ahead")
  if ahead_of_legacy_f "$fmsg" && [ "${msg#"msph: $deck "}" != "${fmsg#"SPHYSICSgen_2D: <stdin> "}" ]; then
    [ "$rc" -lt 128 ] || why="$why crashed (status $rc);"
    if [ "$rc" -ne 0 ]; then
      case "$msg" in "msph: $deck line "[0-9]*) ;; *) why="$why message does not name a line;" ;; esac
      [ "$(ls "$run")" = "INDAT" ] || why="$why files written: $(ls "$run" | tr '\n' ' ');"
    fi
    if [ -z "$why" ]; then
      skip "c_gen_badinput $name: C generator ahead of legacy_f (Fortran: ${fmsg#"SPHYSICSgen_2D: <stdin> "}; C: ${msg:-accepted})"
    else
      fail "c_gen_badinput $name:$why (rc=$rc) $msg"
    fi
    return
  fi
  [ "$rc" -ne 0 ] || why="$why exit status 0;"
  [ "$rc" -lt 128 ] || why="$why crashed (status $rc);"
  case "$msg" in
    "msph: $deck line $line: $item"*) ;;
    *) why="$why message does not name line $line / '$item';" ;;
  esac
  [ "$(printf '%s\n' "$msg" | wc -l)" -eq 1 ] || why="$why not one line;"
  [ "${msg#"msph: $deck "}" = "${fmsg#"SPHYSICSgen_2D: <stdin> "}" ] ||
    why="$why wording differs from the Fortran's [$fmsg];"
  if grep -qi "runtime error\|AddressSanitizer" "$TMP/out.txt" "$TMP/err.txt"; then
    why="$why run-time error text;"
  fi
  [ "$(cat "$run/INDAT")" = "pre-existing INDAT" ] || why="$why INDAT changed;"
  [ "$(ls "$run")" = "INDAT" ] || why="$why files written: $(ls "$run" | tr '\n' ' ');"
  if [ -z "$why" ]; then
    pass "c_gen_badinput $name -> ${msg#"msph: $TMP/"}"
  else
    fail "c_gen_badinput $name:$why (rc=$rc) $msg"
  fi
}

# ---- the cases shared with tests/test_generator_badinput.sh
. "$REPO/tests/gen/bad_deck_cases.sh"

# ---- more: every kind of refusal of the reader and of the checks
setline 1 -1 > "$TMP/deck.txt";                        check start_option 1 "start option"
setline 1 99999999999 > "$TMP/deck.txt";               check integer_overflow 1 "start option"
setline 8 -0.3 > "$TMP/deck.txt";                      check negative_alpha 8 "viscosity value"
setline 8 nan > "$TMP/deck.txt";                       check nan_alpha 8 "viscosity value"
setline 11 0 > "$TMP/deck.txt";                        check hswl_0 11 "maximum depth"
setline 13 3 > "$TMP/deck.txt";                        check bc_3 13 "boundary condition"
setline 14 -1 > "$TMP/deck.txt";                       check dbc_negative 14 "DBC update period"
setline 16 0*2 > "$TMP/deck.txt";                      check zero_repeat 16 "fluid lattice"
setline 16 2* > "$TMP/deck.txt";                       check null_repeat 16 "fluid lattice"
setline 16 'x*2' > "$TMP/deck.txt";                    check bad_repeat 16 "fluid lattice"
setline 16 '2*3*4' > "$TMP/deck.txt";                  check double_star 16 "fluid lattice"
setline 18 '0.03,1d400' > "$TMP/deck.txt";             check overflow_double 18 "particle spacing"
setline 18 '0.0000001,0.03' > "$TMP/deck.txt";         check spacing_tiny 18 "particle spacing"
setline 18 '10,10' > "$TMP/deck.txt";                  check spacing_huge 18 "particle spacing"
setline 19 30 | awk 'NR==17 { sub(/^[^ \t]*/, "4.0,2.0") } { print }' \
    > "$TMP/deck.txt";                                 check floor_to_top 19 "floor inclination"
setline 29 '2.0,0.03' > "$TMP/deck.txt";               check fill_z_reversed 29 "fill region 1 ZMin"
setline 28 '-1e9,1' > "$TMP/deck.txt";                 check fill_far 28 "fill region 1 XMin"
setline 31 '0,0.02' > "$TMP/deck.txt";                 check tmax_0 31 "tmax, out"
setline 31 '3,-1' > "$TMP/deck.txt";                   check out_negative 31 "tmax, out"
setline 33 '0,0,1' > "$TMP/deck.txt";                  check det_interval_0 33 "detailed output"
setline 34 '0,1' > "$TMP/deck.txt";                    check dt_0 34 "initial dt"
setline 35 '-0.2' > "$TMP/deck.txt";                   check cfl_negative 35 "CFL number"
setline 36 '0' > "$TMP/deck.txt";                      check hcoef_0 36 "smoothing-length coefficient"
setline 37 '3' > "$TMP/deck.txt";                      check riemann_3 37 "Riemann solver"
setline 26 1 | head -26 > "$TMP/deck.txt"; printf '%s\n' 2 '0.5,0.5' '0,0' '0.6,0.6' > "$TMP/tail.txt"
cat "$TMP/tail.txt" >> "$TMP/deck.txt";                check list_truncated 31 "particle 2 velocity"
setline 26 1 | head -26 > "$TMP/deck.txt"; echo -3 >> "$TMP/deck.txt"
check list_negative 27 "number of listed particles"
setline 26 3 | head -26 > "$TMP/deck.txt"; printf '%s\n' '2,2' '-0.1' '0,0' >> "$TMP/deck.txt"
check drop_radius 28 "drop radius"
setline 26 1 | head -26 > "$TMP/deck.txt"; printf '%s\n' 60 >> "$TMP/deck.txt"
for k in $(seq 60); do printf '1.0,1.0\n0,0\n' >> "$TMP/deck.txt"; done
sed -n 31,39p "$TMP/good.txt" >> "$TMP/deck.txt";      check list_duplicates_fifty 153 "smoothing-length coefficient"
# reader limits: a long token, a long line, CR-only line ends, a NUL byte
setline 2 "$(printf '1%.0s' $(seq 300))" > "$TMP/deck.txt"; check long_token 2 "kernel"
{ printf '0  '; printf ' %.0s' $(seq 5000); printf '\n5\n'; sed -n '3,$p' "$TMP/good.txt"; } |
  awk 'NR==1 { sub(/^0/, "") } { print }' > "$TMP/deck.txt"; check long_line 1 "start option"
tr '\n' '\r' < "$TMP/good.txt" > "$TMP/deck.txt";       check cr_only 2 "kernel"
setline 2 "$(printf '5\001')" > "$TMP/deck.txt";       check control_char 2 "kernel"

# ---- the legacy_f limits are not applied by msph gen
limit() {
  local name=$1 want=$2 run=$TMP/run_$1
  mkdir -p "$run"
  cp "$TMP/deck.txt" "$TMP/$name.txt"
  (cd "$run" && "$MSPH" gen "$TMP/$name.txt" > /dev/null 2> "$TMP/err.txt"); rc=$?
  local v
  v=$(sed -n "${want}p" "$run/INDAT" 2>/dev/null | tr -d ' ')
  if [ $rc -eq 0 ] && [ -n "$v" ] && [ "$v" -ge "$3" ]; then
    pass "c_gen_badinput $name: generated (INDAT line $want = $v >= $3; legacy_f refuses it)"
  else
    fail "c_gen_badinput $name: rc=$rc INDAT line $want = '$v': $(cat "$TMP/err.txt")"
  fi
}
setline 18 0.005,0.005 > "$TMP/deck.txt";   limit np_limit 26 100000
setline 18 0.001,0.001 | awk 'NR==28 { sub(/^[^ \t]*/, "0.001,0.05") } NR==29 { sub(/^[^ \t]*/, "0.001,0.05") } { print }' \
  > "$TMP/deck.txt";                        limit nb_limit 27 12000

# ---- the deck file itself, and output that cannot be written
mkdir -p "$TMP/nofile"
(cd "$TMP/nofile" && "$MSPH" gen "$TMP/does-not-exist.txt" > /dev/null 2> "$TMP/err.txt"); rc=$?
msg=$(cat "$TMP/err.txt")
if [ $rc -ne 0 ] && [ "$msg" = "msph: $TMP/does-not-exist.txt: cannot open this file: No such file or directory" ] &&
   [ -z "$(ls "$TMP/nofile")" ]; then
  pass "c_gen_badinput missing_deck -> status $rc, $msg"
else
  fail "c_gen_badinput missing_deck: rc=$rc '$msg'"
fi
mkdir -p "$TMP/dirdeck" "$TMP/folder_as_deck"
(cd "$TMP/dirdeck" && "$MSPH" gen "$TMP/folder_as_deck" > /dev/null 2> "$TMP/err.txt"); rc=$?
msg=$(cat "$TMP/err.txt")
case "$msg" in
  "msph: $TMP/folder_as_deck: cannot "*) [ $rc -ne 0 ] && [ -z "$(ls "$TMP/dirdeck")" ] && ok=1 || ok=0 ;;
  *) ok=0 ;;
esac
if [ $ok = 1 ]; then pass "c_gen_badinput folder_as_deck -> status $rc, $msg"
else fail "c_gen_badinput folder_as_deck: rc=$rc '$msg'"; fi
# output folder removed under the program's feet: INDAT cannot be created
mkdir -p "$TMP/gone"
(cd "$TMP/gone" && rmdir "$TMP/gone" && "$MSPH" gen "$TMP/good.txt" > /dev/null 2> "$TMP/err.txt"); rc=$?
msg=$(cat "$TMP/err.txt")
case "$msg" in
  "msph: INDAT: cannot write this file: open failed"*) ok=$([ $rc -eq 2 ] && echo 1 || echo 0) ;;
  *) ok=0 ;;
esac
if [ $ok = 1 ]; then pass "c_gen_badinput folder_gone -> status $rc, $msg"
else fail "c_gen_badinput folder_gone: rc=$rc '$msg'"; fi
# a full disk: IPART is a link to /dev/full
if [ -w /dev/full ]; then
  mkdir -p "$TMP/full"; ln -s /dev/full "$TMP/full/IPART"
  (cd "$TMP/full" && "$MSPH" gen "$TMP/good.txt" > /dev/null 2> "$TMP/err.txt"); rc=$?
  msg=$(cat "$TMP/err.txt")
  case "$msg" in
    "msph: IPART: cannot write this file: write failed"*) ok=$([ $rc -eq 2 ] && echo 1 || echo 0) ;;
    *) ok=0 ;;
  esac
  if [ $ok = 1 ]; then pass "c_gen_badinput disk_full -> status $rc, $msg"
  else fail "c_gen_badinput disk_full: rc=$rc '$msg'"; fi
else
  skip "c_gen_badinput disk_full: no /dev/full"
fi
# usage errors of msph gen
"$MSPH" gen > /dev/null 2>&1; rc=$?
if [ $rc -ne 0 ]; then pass "c_gen_badinput no_deck_argument -> status $rc"
else fail "c_gen_badinput no_deck_argument: status 0"; fi
exit $FAILED
