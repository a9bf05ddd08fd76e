#!/usr/bin/env bash
# The step-by-step debugging dumps (MSPH_DUMP_STEPS) of legacy_f against
# the dumps of the instrumented legacy solver in sphysics-ref/V1_*/dumps
# (steps 1, 2, 30 before and after the MLS filter; single XZ) and
# V2_*/dumps (steps 1, 2; double XZ): every dump byte-identical.
set -u
. "$(dirname "$0")/tools/common.sh"
if [ ! -d "$REF" ]; then skip "dumps: $REF not found"; exit 0; fi
for v in V1_dambreak_wendland_mls V2_dambreak_cubic_nofilter_double; do
  r=$REF/$v; [ -d "$r/dumps" ] || { skip "$v: no dumps"; continue; }
  w=$(tmpdir)
  (cd "$w" && "$BIN/SPHYSICSgen_2D" < "$r/deck.txt" > gen.log 2>&1 &&
   awk 'NR==31 {print "  0.0055"; next} {print}' INDAT > INDAT.short && mv INDAT.short INDAT &&
   MSPH_DUMP_STEPS=1,2,30 "$BIN/SPHYSICS_2D" > solve.log 2>&1) || { fail "$v: run failed"; rm -rf "$w"; continue; }
  files=$(cd "$r/dumps" && ls dump_*.txt)
  bad=$(cmp_files "$r/dumps" "$w" $files)
  if [ -n "$bad" ]; then fail "$v dumps differ:$bad"; else pass "$v dumps ($(echo $files | wc -w) files identical)"; fi
  rm -rf "$w"
done
exit $FAILED
