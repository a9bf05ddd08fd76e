#!/usr/bin/env bash
# legacy_f against the real SPHysics 2D v2.2 (../shared/sphysics-ref):
# for every reference folder, generator files and solver files must be
# byte-identical (issue 2, acceptance).  Two folders at a time.
set -u
. "$(dirname "$0")/tools/common.sh"
if [ ! -d "$REF" ]; then skip "sphysics-ref: $REF not found"; exit 0; fi
# (examples/ holds the shipped SPHysics decks, no stored outputs: not a
# reference folder)
ls -d "$REF"/*/ "$REF"/generator/*/ | sed 's:/$::' | grep -v -e '/generator$' -e '/examples$' |
  xargs -P 2 -n 1 "$REPO/tests/tools/check_ref_folder.sh"
