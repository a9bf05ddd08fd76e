#!/usr/bin/env bash
# msph (the C port) against the real SPHysics 2D v2.2: `msph gen deck.txt`
# and `msph solve` in a fresh folder for every reference folder of
# ../shared/sphysics-ref; every stored generator and solver file must be
# byte-identical (issue 4).  Two folders at a time.
set -u
. "$(dirname "$0")/tools/common.sh"
if [ ! -d "$REF" ]; then skip "sphysics-ref: $REF not found"; exit 0; fi
export GEN="$BIN/msph gen" GEN_TAKES_PATH=1 SOLVE="$BIN/msph solve --quiet" LABEL_PREFIX="msph "
# (examples/ holds the shipped SPHysics decks, no stored outputs: not a
# reference folder)
# The full Case1 (18327 steps, minutes) is the long check of make
# test-long (tests/long/sphysics_ref_long.sh), not of make test.
long=$(cat "$REPO/tests/long/long_refs.txt" | grep -v '^#')
for l in $long; do skip "$l: a long check, run by make test-long"; done
ls -d "$REF"/*/ "$REF"/*/*_variant/ "$REF"/generator/*/ | sed 's:/$::' | grep -v -e '/generator$' -e '/examples$' |
  grep -v -x -F "$(for l in $long; do echo "$REF/$l"; done)" |
  xargs -P 2 -n 1 "$REPO/tests/tools/check_ref_folder.sh"
