#!/usr/bin/env bash
# make test-long: the reference folders of tests/long/long_refs.txt (the
# full SPHysics Case1, 18327 steps) through legacy_f and msph, every stored
# file byte for byte, as tests/test_*_sphysics_ref.sh do for the others.
# Ends with "N passed, N failed".
set -u
. "$(dirname "$0")/../tools/common.sh"
if [ ! -d "$REF" ]; then skip "sphysics-ref: $REF not found"; echo "0 passed, 0 failed"; exit 0; fi
log=$(mktemp); trap 'rm -f "$log"' EXIT
for l in $(grep -v '^#' "$REPO/tests/long/long_refs.txt"); do
  echo "$REF/$l"
done | xargs -P 2 -I{} bash -c '
  "$0/tests/tools/check_ref_folder.sh" "$1"
  GEN="$0/build/bin/msph gen" GEN_TAKES_PATH=1 SOLVE="$0/build/bin/msph solve --quiet" LABEL_PREFIX="msph " \
    "$0/tests/tools/check_ref_folder.sh" "$1"' "$REPO" {} | tee "$log"
p=$(grep -c '^PASS' "$log"); f=$(grep -c '^FAIL' "$log")
echo "$p passed, $f failed"
[ "$f" -eq 0 ]
