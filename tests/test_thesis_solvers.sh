#!/usr/bin/env bash
# legacy_f and msph on the geometry of the thesis decks (issue 6): each deck
# of inputs/thesis/ that uses the Micro-SPH geometry (ceiling, moving lid,
# cylinder, fluid offset, free drops, adhesion models) cut to a few dozen
# steps (tmax/200, snapshots every tmax/400), generated and solved by both
# programs: legacy_f (SPHYSICSgen_2D < deck, then SPHYSICS_2D in the
# folder) and msph (msph run); every file either writes must be
# byte-identical (the logs gen.out, sph.out and stdout excepted).
set -u
. "$(dirname "$0")/tools/common.sh"
for p in "$BIN/msph" "$BIN/SPHYSICSgen_2D" "$BIN/SPHYSICS_2D"; do
  [ -x "$p" ] || { fail "thesis_solvers: $p missing (run make)"; exit 1; }
done
w=$(tmpdir); trap 'rm -rf "$w"' EXIT

# cut DECK OUT: the deck with its "tmax,out" answer (the first answer line
# after END MICRO-SPH that names tmax) replaced by tmax/200, tmax/400
cut_deck() {
  awk 'BEGIN { after = 0; done = 0 }
       /^END[ \t]+MICRO-SPH/ { after = 1; print; next }
       after && !done && /tmax/ && $1 ~ /^[0-9.eE+-]+,[0-9.eE+-]+$/ {
         split($1, v, ","); printf "%.6g,%.6g\t\t\tInput the tmax and out (cut)\n", v[1] / 200, v[1] / 400
         done = 1; next }
       { print }
       END { if (!done) exit 3 }' "$1" > "$2"
}

for deck in poiseuille/poiseuille cavity_re100/cavity_re100 cylinder/cylinder \
            droplet/d20 drop_on_surface/sigma5000 parallel_plates/m1_beta10 \
            parallel_plates/m2_beta10; do
  name=${deck//\//_}
  if ! cut_deck "$REPO/inputs/thesis/$deck.txt" "$w/$name.txt"; then
    fail "$deck: no 'tmax,out' answer after END MICRO-SPH"; continue
  fi
  mkdir -p "$w/$name.f"
  if ! (cd "$w/$name.f" && "$BIN/SPHYSICSgen_2D" < "$w/$name.txt" > gen.out 2>&1 &&
        "$BIN/SPHYSICS_2D" > stdout.log 2>&1); then
    fail "$deck: legacy_f failed: $(tail -2 "$w/$name.f/"*.log "$w/$name.f/gen.out" 2>/dev/null | tr '\n' ' ')"; continue
  fi
  if ! "$BIN/msph" run "$w/$name.txt" -o "$w/$name.c" --quiet > "$w/$name.c.log" 2>&1; then
    fail "$deck: msph failed: $(tail -2 "$w/$name.c.log" | tr '\n' ' ')"; continue
  fi
  files=$(cd "$w/$name.f" && ls | grep -v -e '^gen\.out$' -e '^sph\.out$' -e '^stdout\.log$')
  nsnap=$(cd "$w/$name.f" && ls PART_* 2> /dev/null | wc -l)
  bad=$(cmp_files "$w/$name.f" "$w/$name.c" $files)
  missing=$(for f in $files; do [ -e "$w/$name.c/$f" ] || echo -n " $f"; done)
  if [ -z "$bad$missing" ] && [ "$nsnap" -ge 1 ]; then
    pass "$deck: legacy_f and msph identical ($(echo $files | wc -w) files, $nsnap snapshots)"
  else
    fail "$deck: differ:$bad; missing in msph:$missing; $nsnap snapshots"
  fi
done
exit ${FAILED:-0}
