#!/usr/bin/env bash
# legacy_f against the real SPHysics 2D v2.2 (../shared/sphysics-ref):
# for every reference folder, generator files and solver files must be
# byte-identical (issue 2, acceptance).  Two folders at a time.
set -u
. "$(dirname "$0")/tools/common.sh"
if [ ! -d "$REF" ]; then skip "sphysics-ref: $REF not found"; exit 0; fi
# (examples/ holds the shipped SPHysics decks, no stored outputs: not a
# reference folder)
# The full Case1 (18327 steps, minutes) is the long check of make
# test-long (tests/long/sphysics_ref_long.sh), not of make test.
long=$(cat "$REPO/tests/long/long_refs.txt" | grep -v '^#')
for l in $long; do skip "$l: a long check, run by make test-long"; done
ls -d "$REF"/*/ "$REF"/*/*_variant/ "$REF"/generator/*/ | sed 's:/$::' | grep -v -e '/generator$' -e '/examples$' |
  grep -v -x -F "$(for l in $long; do echo "$REF/$l"; done)" |
  xargs -P 2 -n 1 "$REPO/tests/tools/check_ref_folder.sh"
