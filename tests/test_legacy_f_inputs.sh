#!/usr/bin/env bash
# legacy_f reproduces the stored legacy outputs of every deck in
# inputs/short/ (compare/reference/*.h5) byte for byte.
exec "$(dirname "$0")/tools/check_inputs.sh"
