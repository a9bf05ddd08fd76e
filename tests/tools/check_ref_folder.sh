#!/usr/bin/env bash
# check_ref_folder.sh REFDIR [LABEL]
# Runs the generator on REFDIR/deck.txt in a fresh folder, compares every
# generator file stored in REFDIR byte for byte, then (if REFDIR holds
# solver outputs) runs the solver there and compares every stored solver
# file.  The programs are $GEN (see run_gen in common.sh) and $SOLVE (run in
# the folder), by default legacy_f's (GEN_ONLY=1: the generator files
# only).  V3_restart-style folders
# (INDAT.stage1 present) are run in two stages.  Prints one PASS/FAIL line.
set -u
. "$(dirname "$0")/common.sh"
GEN=${GEN:-$BIN/SPHYSICSgen_2D}
SOLVE=${SOLVE:-$BIN/SPHYSICS_2D}
r=$1
# the folder's name below the reference root: W5_.../restart_variant for a
# variant kept inside a reference folder
rel=${r%/}; rel=${rel#"$REF"/}; rel=${rel##*/sphysics-ref/}; rel=${rel#generator/}
label=${LABEL_PREFIX:-}${2:-$rel}
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
deckdir=$r
# a variant without a deck of its own (W5/restart_variant) runs its
# parent's deck
deck=$r/deck.txt
[ -f "$deck" ] || deck=$(dirname "$r")/deck.txt
# a restart folder holds no generator files (V3_restart: take them from
# the sibling folder with the same deck), or a restart variant holds the
# restart INDAT (W5/restart_variant: take them from the parent)
if [ ! -f "$r/deck.txt" ] && [ -f "$(dirname "$r")/IPART" ]; then
  deckdir=$(dirname "$r")
elif [ ! -f "$r/IPART" ]; then
  for d in "$(dirname "$r")"/*/; do
    if [ -f "$d/IPART" ] && cmp -s "$d/deck.txt" "$deck"; then deckdir=${d%/}; break; fi
  done
fi
# input files the deck names (the prescribed paddle motion file, W4): a file
# of REFDIR whose name is the first word of a deck line is copied in first
inputs=""
# and the sliding wedge's motion table, which the solver reads under a
# fixed name (W7; spec floating-bodies.md 9)
for t in $(awk '{print $1}' "$deck" | tr -d '\r' | sort -u) Benchmark_4_run30.txt; do
  case $t in */*|.*) continue ;; esac
  [ -f "$r/$t" ] && [ "$t" != deck.txt ] && { cp "$r/$t" "$w/$t"; chmod u+w "$w/$t"; inputs="$inputs $t"; }
done
# a folder where the real generator stops (G21, G22: no INDAT, its gen.out
# kept): ours must refuse, naming the deck line, and write no file
if [ ! -f "$deckdir/INDAT" ] && [ -f "$r/gen.out" ]; then
  if (cd "$w" && run_gen "$deck" > gen.log 2>&1); then
    fail "$label: the legacy generator stops here ($(grep -v '^[[:space:]]*$' "$r/gen.out" | tail -1 | sed 's/^ *//')), ours went on"
    exit 0
  fi
  msg=$(grep -m1 -E 'line [0-9]+:' "$w/gen.log" || tail -1 "$w/gen.log")
  left=$(cd "$w" && ls | grep -vxF gen.log $(for t in $inputs; do printf -- '-e %s ' "$t"; done))
  if ! grep -qE 'line [0-9]+:' <<< "$msg"; then fail "$label: refused without naming the deck line: $msg"
  elif grep -q 'not supported' <<< "$msg"; then fail "$label: refused an option as unsupported before the legacy's stop: $msg"
  elif [ -n "$left" ]; then fail "$label: refused but wrote: $(echo $left)"
  else pass "$label: the legacy generator stops here, refused cleanly: ${msg#*deck.txt }"; fi
  exit 0
fi
if ! (cd "$w" && run_gen "$deck" > gen.log 2>&1); then
  # an option that is not supported yet (tests/tools/pending_refs.tsv): the
  # generator must stop cleanly, naming the deck line, and write nothing
  pend=$(awk -F'\t' -v f="$rel" '$1 == f {print "issue " $2 ": " $3}' "$REPO/tests/tools/pending_refs.tsv")
  msg=$(grep -v '^[[:space:]]*$' "$w/gen.log" | grep -m1 -E 'line [0-9]+:' || tail -1 "$w/gen.log")
  left=$(cd "$w" && ls | grep -v '^gen\.log$' | grep -vxF -e gen.log $(for t in $inputs; do printf -- '-e %s ' "$t"; done))
  if [ -z "$pend" ]; then fail "$label: generator failed: $(tail -1 "$w/gen.log")"
  elif ! grep -qE 'line [0-9]+:' <<< "$msg"; then fail "$label: refused without naming the deck line: $msg"
  elif [ -n "$left" ]; then fail "$label: refused but wrote: $(echo $left)"
  else pass "$label: not supported yet ($pend), refused cleanly: ${msg#*deck.txt }"; fi
  exit 0
fi
solver_ref=0; { ls "$r"/PART_* || [ -f "$r/EPART" ]; } >/dev/null 2>&1 && solver_ref=1
genfiles=$GEN_FILES
# in a solver folder RESTART is the solver's, not the generator's
[ $solver_ref = 1 ] && genfiles=${GEN_FILES/RESTART/}
bad=$(cmp_files "$deckdir" "$w" $genfiles)
# a known difference (tests/tools/known_diffs.tsv): that file must agree
# with its one listed line left out, and that line must still differ
known=""
while IFS=$'\t' read -r kf kfile kline kwhy; do
  [ "$kf" = "$rel" ] || continue
  case " $bad " in *" $kfile "*) ;; *) bad="$bad $kfile(known difference at line $kline is gone: remove its row)"; continue ;; esac
  if cmp -s <(sed "${kline}d" "$deckdir/$kfile") <(sed "${kline}d" "$w/$kfile"); then
    bad=$(echo " $bad " | sed "s/ $kfile / /"); bad=${bad% }; bad=${bad% }
    known="$known except the known difference: $kfile line $kline ($kwhy)"
  fi
done < <(grep -v '^#' "$REPO/tests/tools/known_diffs.tsv")
# the XZ precision answer (last deck question) must reach the solver
want=$(grep -v '^[[:space:]]*$' "$deck" | tail -1 | awk '{print ($1 == 2) ? 8 : 4}')
got=$(awk 'NR==1 {print $1}' "$w/precision_kind.2D" 2>/dev/null)
[ "$got" = "$want" ] || bad="$bad precision_kind.2D(kind=$got, deck says $want)"
if [ -n "$bad" ]; then fail "$label: generator files differ:$bad"; exit 0; fi
if [ $solver_ref = 0 ] || [ "${GEN_ONLY:-0}" = 1 ]; then
  pass "$label (generator files identical${known})"; exit 0
fi
# solver_refused LOG STAGE: the solver failed; a folder whose generator
# part is supported but whose solver part is not yet (pending_refs.tsv)
# passes when the solver stopped cleanly, naming the file and the reason,
# before writing any solver file (also in stage 1 of a two-stage folder)
solver_refused() {
  local log=$1 stage=$2 pend msg wrote
  pend=$(awk -F'\t' -v f="$rel" '$1 == f {print "issue " $2 ": " $3}' "$REPO/tests/tools/pending_refs.tsv")
  msg=$(grep -m1 -E ': .*line [0-9]+|not supported' "$w/$log" || tail -1 "$w/$log")
  wrote=$(cd "$w" && ls PART_* EPART DT ENERGY 2>/dev/null)
  if [ -z "$pend" ]; then fail "$label: solver ${stage}failed: $(tail -1 "$w/$log")"
  elif [ -n "$wrote" ]; then fail "$label: the solver refused but wrote: $(echo $wrote)"
  elif ! grep -qE 'not supported|line [0-9]+' <<< "$msg"; then fail "$label: the solver stopped without a reason: $msg"
  else pass "$label: generator files identical; solver ${stage}not supported yet ($pend), refused cleanly: $msg"; fi
}
start=$(date +%s)
if [ -f "$r/INDAT.stage1" ]; then
  cp "$r/INDAT.stage1" "$w/INDAT"; chmod u+w "$w/INDAT"
  (cd "$w" && $SOLVE > solve1.log 2>&1) || { solver_refused solve1.log "stage 1 "; exit 0; }
  # stage 2: INDAT.stage2 where the folder keeps one (W12: start option 3,
  # which appends to DT), else the folder's INDAT (V3_restart)
  if [ -f "$r/INDAT.stage2" ]; then cp "$r/INDAT.stage2" "$w/INDAT"; else cp "$r/INDAT" "$w/INDAT"; fi
  chmod u+w "$w/INDAT"
fi
if ! (cd "$w" && $SOLVE > solve.log 2>&1); then
  solver_refused solve.log ""
  exit 0
fi
files=$(cd "$r" && ls $SOLVER_FILES_GLOB 2>/dev/null)
bad=$(cmp_files "$r" "$w" $files)
n=$(echo $files | wc -w)
if [ -n "$bad" ]; then
  fail "$label: solver files differ:$bad"
else
  pass "$label ($n solver files identical, $(( $(date +%s) - start )) s)"
fi
