#!/usr/bin/env bash
# The exact checkpoint on every deck of inputs/short/ (issue 17,
# docs/checkpoint.md): each solve is `msph solve --checkpoint` killed by
# SIGKILL where it would write its 2nd checkpoint, then `msph solve
# --resume` (tests/tools/solve_kill_resume.sh); the outputs must be the
# stored legacy_f outputs compare/reference/<deck>.h5 byte for byte (as
# test_msph_inputs.sh demands of a plain run).  Every integrator, boundary
# condition, the Riemann solvers, kernel corrections, floating bodies, the
# wedge, Micro-SPH and the legacy restart decks (both stages).
. "$(dirname "$0")/tools/common.sh"
log=$(mktemp); trap 'rm -f "$log"' EXIT
export GEN="$BIN/msph gen" GEN_TAKES_PATH=1 SOLVE="$REPO/tests/tools/solve_kill_resume.sh" \
  LABEL_PREFIX="kill -9 + resume: " KILL_LOG=$log KILL_BEFORE=2
"$REPO/tests/tools/check_inputs.sh"; rc=$?
k=$(grep -c ' killed$' "$log"); n=$(grep -c . "$log")
# the kill must have happened in most runs, or the test shows little
if [ "$k" -ge 10 ]; then pass "checkpoint decks: $k of $n solves killed before their 2nd checkpoint and resumed"
else fail "checkpoint decks: only $k of $n solves were killed"; rc=1; fi
exit $rc
