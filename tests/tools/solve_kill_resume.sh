#!/usr/bin/env bash
# solve_kill_resume.sh -- a $SOLVE for run_case.sh / check_inputs.sh that
# runs `msph solve --checkpoint`, killed (SIGKILL, by itself) where it would
# write checkpoint ${KILL_BEFORE:-2} (MSPH_TEST_KILL_BEFORE_CHECKPOINT,
# src_c/msph_solve.c), then `msph solve --resume`: its outputs must be
# those of a plain `msph solve` (docs/checkpoint.md).  A run with fewer
# snapshots is not killed and is resumed from its last checkpoint.
BIN=${MSPH_BIN:-$(cd "$(dirname "$0")/../.." && pwd)/build/bin}
MSPH_TEST_KILL_BEFORE_CHECKPOINT=${KILL_BEFORE:-2} "$BIN/msph" solve --quiet --checkpoint
rc=$?
[ $rc = 0 ] || [ $rc = 137 ] || exit $rc
# KILL_LOG: a file that gets one line per solve: the folder and whether it was killed
[ -n "${KILL_LOG:-}" ] && echo "$(basename "$(dirname "$PWD")") $([ $rc = 137 ] && echo killed || echo not-killed)" >> "$KILL_LOG"
exec "$BIN/msph" solve --quiet --resume
