#!/usr/bin/env bash
# Runs every test script tests/test_*.sh (in name order) and sums up.
# Each script prints lines "PASS <name>", "FAIL <name> ..." or
# "SKIP <name> ..."; the last line of this runner is "N passed, N failed".
# Usage: tests/run_tests.sh [pattern]   (pattern filters script names)
set -u
cd "$(dirname "$0")/.."
pat=${1:-}
log=build/test-logs; mkdir -p "$log"
pass=0; fail=0; skip=0
for t in tests/test_*.sh; do
  name=$(basename "$t" .sh)
  [ -n "$pat" ] && [[ "$name" != *$pat* ]] && continue
  echo "== $name"
  start=$(date +%s)
  "$t" > "$log/$name.log" 2>&1
  rc=$?
  grep -E '^(PASS|FAIL|SKIP)' "$log/$name.log"
  p=$(grep -c '^PASS' "$log/$name.log"); f=$(grep -c '^FAIL' "$log/$name.log"); s=$(grep -c '^SKIP' "$log/$name.log")
  if [ $rc -ne 0 ] && [ "$f" -eq 0 ]; then
    echo "FAIL $name: script exited with status $rc (log: $log/$name.log)"; f=1
    tail -5 "$log/$name.log" | sed 's/^/    /'
  fi
  pass=$((pass + p)); fail=$((fail + f)); skip=$((skip + s))
  echo "   ($(( $(date +%s) - start )) s)"
done
echo "$skip skipped"
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
