#!/usr/bin/env bash
# msph (gen + solve) reproduces the stored legacy_f outputs of every deck
# in inputs/short/ (compare/reference/*.h5) byte for byte.
. "$(dirname "$0")/tools/common.sh"
export GEN="$BIN/msph gen" GEN_TAKES_PATH=1 SOLVE="$BIN/msph solve --quiet" LABEL_PREFIX="msph "
exec "$REPO/tests/tools/check_inputs.sh"
