#!/usr/bin/env bash
# legacy_f's solver on malformed input (the cases of
# tests/tools/solver_badinput.sh): a message naming the file, line and
# item, non-zero status, no runtime error, no existing output touched.
exec "$(dirname "$0")/tools/solver_badinput.sh" legacy
