# Shared helpers for the test scripts (sourced).
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
BIN=${MSPH_BIN:-$REPO/build/bin}   # MSPH_BIN: test other builds (make test-sanitize)
REF=${SPHYSICS_REF:-$REPO/../shared/sphysics-ref}
GEN_FILES="INDAT IPART matlabin gate obstacle wavemaker fort.66 Floating_Bodies.txt Tsunami_Landslide.txt Benchmark_4_initialPositions.dat NORMALS.init RESTART"
SOLVER_FILES_GLOB="PART_* DETPART_* VORT_* EPART DT ENERGY RESTART Floating_Bodies.RESTART MovingBodyHistory.out fort.34"
tmpdir() { mktemp -d "${TMPDIR:-/tmp}/msph-test.XXXXXX"; }
pass() { echo "PASS $*"; }
fail() { echo "FAIL $*"; FAILED=1; }
skip() { echo "SKIP $*"; }
FAILED=0
# cmp_files REFDIR TESTDIR FILE...: byte comparison; prints the differing names
# (the FILEs REFDIR has; missing from TESTDIR counts as differing).  First
# one comparison of all of them end to end: when every file is a regular
# file with the same size on both sides, equal concatenations mean equal
# files; only otherwise file by file (a few processes instead of one per
# file: test_hybrid compares some 7000 files)
cmp_files() {
  local r=$1 t=$2; shift 2; local bad="" f have=() plain=1
  for f in "$@"; do
    [ -e "$r/$f" ] || continue
    have+=("$f"); [ -f "$r/$f" ] && [ -f "$t/$f" ] || plain=0
  done
  if [ $plain = 1 ] && [ ${#have[@]} -gt 1 ] &&
     [ "$(cd "$r" && stat -c %s -- "${have[@]}")" = "$(cd "$t" && stat -c %s -- "${have[@]}")" ] &&
     cmp -s <(cd "$r" && cat -- "${have[@]}") <(cd "$t" && cat -- "${have[@]}"); then
    echo ""; return
  fi
  for f in "${have[@]}"; do
    cmp -s "$r/$f" "$t/$f" || bad="$bad $f"
  done
  echo "$bad"
}
# gen_folder DECK DIR: legacy_f's generator on DECK in the new folder DIR
# (its log in DIR/gen.log); the generator's status
gen_folder() { mkdir -p "$2" && (cd "$2" && "$BIN/SPHYSICSgen_2D" < "$1" > gen.log 2>&1); }
# run_gen DECK: the generator of the program under test on DECK, in the
# current folder: legacy_f's reads the deck on stdin; with
# GEN_TAKES_PATH=1 (msph gen) the deck path is an argument
run_gen() {
  if [ "${GEN_TAKES_PATH:-0}" = 1 ]; then $GEN "$1"; else $GEN < "$1"; fi
}
# expect WANT LABEL CMD...: PASS when the command exits with WANT; its
# output (stdout and stderr) is left in $OUT for has
expect() {
  local want=$1 label=$2; shift 2
  OUT=$("$@" 2>&1); local rc=$?
  if [ $rc -eq "$want" ]; then pass "$label"
  else fail "$label: exit $rc, expected $want: $(echo "$OUT" | tail -2 | tr '\n' ' ')"; fi
}
# has LABEL TEXT: PASS when $OUT contains TEXT
has() {
  if grep -qF -- "$2" <<< "$OUT"; then pass "$1"; else fail "$1: no '$2' in: $(echo "$OUT" | tail -3 | tr '\n' ' ')"; fi
}
# vrows DIR NAME ARGS...: msph-validate ARGS (its rows kept in
# DIR/NAME.tsv, its messages in DIR/NAME.err); one PASS/FAIL per row, a
# FAIL when it cannot measure
vrows() {
  local d=$1 name=$2; shift 2
  "$BIN/msph-validate" "$@" > "$d/$name.tsv" 2> "$d/$name.err"; local rc=$?
  if [ $rc -eq 2 ] || [ ! -s "$d/$name.tsv" ]; then
    fail "$name: msph-validate could not measure: $(head -1 "$d/$name.err")"; return
  fi
  local c m v r t s
  while IFS=$'\t' read -r c m v r t s; do
    if [ "$s" = PASS ]; then pass "$c $m = $v (reference $r, tolerance $t)"
    else fail "$c $m = $v (reference $r, tolerance $t)"; fi
  done < "$d/$name.tsv"
}
# ahead_of_legacy_f MSG: true when MSG is legacy_f's generator refusing, as
# not supported, an option that msph gen implements (issue 12: interior
# walls, obstacles, wavemakers, gates, geometry 2 = BEACH; issue 13:
# floating bodies, the sliding wedge)
ahead_of_legacy_f() {
  [[ $1 == *"not supported by legacy_f"* ]] &&
    [[ $1 == *": add interior wall: "* || $1 == *": add obstacle: "* ||
       $1 == *": add wavemaker: "* || $1 == *": add gate: "* ||
       $1 == *": geometry: answer 2 "* || $1 == *": add floating body: "* ||
       $1 == *": add sliding wedge: "* ]]
}
