# shellcheck shell=bash
# count_pairs_build.sh -- (sourced after common.sh) COUNT_PAIRS: the pair
# counter of tests/tools/count_pairs.c, compiled into build/tools/ when it
# is missing or older than its source (the Makefile has the same rule for
# make bench).  count_pairs_build returns 1 when the compiler fails.
COUNT_PAIRS=$REPO/build/tools/count_pairs
count_pairs_build() {
  local src=$REPO/tests/tools/count_pairs.c
  [ -x "$COUNT_PAIRS" ] && [ "$COUNT_PAIRS" -nt "$src" ] && return 0
  mkdir -p "$(dirname "$COUNT_PAIRS")" &&
    ${CC:-gcc} -std=c11 -O2 -Wall -Wextra -o "$COUNT_PAIRS" "$src" -lm
}
