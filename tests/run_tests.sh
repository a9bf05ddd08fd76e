#!/usr/bin/env bash
# Runs every test script tests/test_*.sh and sums up.  Each script prints
# lines "PASS <name>", "FAIL <name> ..." or "SKIP <name> ..."; the last
# line of this runner is "N passed, N failed".
# Usage: tests/run_tests.sh [pattern]   (pattern filters script names)
# The scripts run JOBS at a time (default: the number of cores, nproc;
# JOBS=1 runs them one after the other).  Each script's output goes to
# build/test-logs/<name>.log; its PASS/FAIL/SKIP lines and its time are
# printed when it and every script before it in name order have finished,
# so the report reads in name order whatever JOBS is.  The scripts of
# ALONE run with no other script beside them.  The runner assumes a built
# tree (make test builds first, make -j): no script may rebuild what
# another uses (docs/testing.md "Running the suite in parallel").
set -u
cd "$(dirname "$0")/.."
pat=${1:-}
log=build/test-logs; mkdir -p "$log"
JOBS=${JOBS:-$(nproc 2>/dev/null || echo 1)}
[[ $JOBS =~ ^[1-9][0-9]*$ ]] || JOBS=1
# scripts that must not share the machine with another (none at present:
# every script works in its own temporary folder or build/ subfolder, and
# test_hybrid's `make hybrid` only links objects that make test built)
ALONE=" ${TESTS_ALONE:-} "
# the longest scripts start first, so that the short ones fill the cores
# beside them (the report stays in name order)
FIRST=" test_hybrid test_legacy_f_sphysics_ref test_msph_sphysics_ref test_newcomer test_bindings test_c_gen "
names=(); order=()
for t in tests/test_*.sh; do
  name=$(basename "$t" .sh)
  [ -n "$pat" ] && [[ "$name" != *$pat* ]] && continue
  names+=("$name"); rm -f "$log/$name.status"
done
for name in $FIRST; do [[ " ${names[*]} " == *" $name "* ]] && order+=("$name"); done
for name in "${names[@]}"; do [[ "$FIRST" == *" $name "* ]] || order+=("$name"); done
printf 'script\twall_s\tuser_s\tsys_s\n' > "$log/times.tsv"

# run_one NAME: the script, its output in its log; NAME.status holds its
# exit status, its time in seconds and its user and system CPU seconds
# (build/test-logs/times.tsv collects them: name, wall, user, system)
run_one() {
  local name=$1 start rc cpu TIMEFORMAT='%U %S'
  start=$(date +%s)
  { time "tests/$name.sh" > "$log/$name.log" 2>&1 < /dev/null; } 2> "$log/$name.cpu"
  rc=$?
  read -r cpu < "$log/$name.cpu"; rm -f "$log/$name.cpu"
  echo "$rc $(( $(date +%s) - start )) $cpu" > "$log/$name.status.tmp"
  mv "$log/$name.status.tmp" "$log/$name.status"
}
# report NAME: its lines, as the serial runner printed them
report() {
  local name=$1 rc secs p f s
  read -r rc secs ucpu scpu < "$log/$name.status"
  echo "== $name"
  grep -E '^(PASS|FAIL|SKIP)' "$log/$name.log"
  p=$(grep -c '^PASS' "$log/$name.log"); f=$(grep -c '^FAIL' "$log/$name.log"); s=$(grep -c '^SKIP' "$log/$name.log")
  if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then
    echo "FAIL $name: script exited with status $rc (log: $log/$name.log)"; f=1
    tail -5 "$log/$name.log" | sed 's/^/    /'
  fi
  pass=$((pass + p)); fail=$((fail + f)); skip=$((skip + s))
  echo "   ($secs s)"
  printf '%s\t%s\t%s\t%s\n' "$name" "$secs" "$ucpu" "$scpu" >> "$log/times.tsv"
}

pass=0; fail=0; skip=0
n=${#names[@]}; started=0; shown=0; running=0; alone_running=0
trap 'kill $(jobs -p) 2>/dev/null; exit 130' INT TERM
while [ $shown -lt $n ]; do
  # start what may start, then print every finished one in order, then
  # wait for one to finish
  while [ $started -lt $n ] && [ $running -lt $JOBS ] && [ $alone_running = 0 ]; do
    name=${order[started]}
    if [[ "$ALONE" == *" $name "* ]]; then
      [ $running -gt 0 ] && break
      alone_running=1
    fi
    run_one "$name" &
    started=$((started + 1)); running=$((running + 1))
  done
  while [ $shown -lt $n ] && [ -e "$log/${names[shown]}.status" ]; do
    report "${names[shown]}"; shown=$((shown + 1))
  done
  [ $shown -lt $n ] || break
  wait -n 2>/dev/null; wrc=$?
  running=0; alone_running=0
  for ((i = 0; i < started; i++)); do
    name=${order[i]}
    if [ ! -e "$log/$name.status" ]; then
      # (no job left but no status: the runner's job died, the script failed)
      [ $wrc = 127 ] && { echo "125 0 0 0" > "$log/$name.status"; continue; }
      running=$((running + 1))
      [[ "$ALONE" == *" $name "* ]] && alone_running=1
    fi
  done
done
wait
echo "$skip skipped"
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
