#!/usr/bin/env bash
# check_ref_solver.sh REFDIR [LABEL]
# The solver half of check_ref_folder.sh, for working on a solver before
# the generator makes the same files: copies the generator files stored
# in REFDIR (for a variant without a deck of its own, W5/restart_variant,
# those of its parent), the solver's input files and precision_kind.2D
# (from the deck's last answer) into a fresh folder, runs $SOLVE there
# (two stages where REFDIR holds INDAT.stage1) and compares every stored
# solver file byte for byte.  Prints one PASS/FAIL line; KEEP=1 leaves
# the run folder and prints its path.
set -u
. "$(dirname "$0")/common.sh"
SOLVE=${SOLVE:-$BIN/SPHYSICS_2D}
r=${1%/}
rel=${r##*/sphysics-ref/}
label=${2:-$rel}
w=$(tmpdir)
[ "${KEEP:-0}" = 1 ] && echo "run folder: $w" || trap 'rm -rf "$w"' EXIT
src=$r
deck=$r/deck.txt
if [ ! -f "$r/deck.txt" ]; then src=$(dirname "$r"); deck=$src/deck.txt; fi
for f in $GEN_FILES; do [ -f "$src/$f" ] && cp "$src/$f" "$w/$f"; done
for f in $GEN_FILES Benchmark_4_run30.txt; do [ -f "$r/$f" ] && cp "$r/$f" "$w/$f"; done
for t in $(awk '{print $1}' "$deck" | tr -d '\r' | sort -u); do
  case $t in */*|.*) continue ;; esac
  [ -f "$r/$t" ] && [ "$t" != deck.txt ] && cp "$r/$t" "$w/$t"
done
chmod -R u+w "$w"
k=$(grep -v '^[[:space:]]*$' "$deck" | tail -1 | awk '{print ($1 == 2) ? 8 : 4}')
printf '%12d   XZ kind of the solver positions: 4 single, 8 double (deck answer 1 / 2)\n' "$k" > "$w/precision_kind.2D"
if [ -f "$r/INDAT.stage1" ]; then
  cp "$r/INDAT.stage1" "$w/INDAT"; chmod u+w "$w/INDAT"
  (cd "$w" && $SOLVE > solve1.log 2>&1) || { fail "$label: solver stage 1 failed: $(tail -1 "$w/solve1.log")"; exit 0; }
  if [ -f "$r/INDAT.stage2" ]; then cp "$r/INDAT.stage2" "$w/INDAT"; else cp "$r/INDAT" "$w/INDAT"; fi
  chmod u+w "$w/INDAT"
fi
(cd "$w" && $SOLVE > solve.log 2>&1) || { fail "$label: solver failed: $(tail -1 "$w/solve.log")"; exit 0; }
files=$(cd "$r" && ls $SOLVER_FILES_GLOB 2>/dev/null)
bad=$(cmp_files "$r" "$w" $files)
if [ -n "$bad" ]; then fail "$label: solver files differ:$bad"
else pass "$label ($(echo $files | wc -w) solver files identical)"; fi
