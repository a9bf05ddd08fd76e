#!/usr/bin/env bash
# make bench's script (tests/tools/bench.sh, docs/performance.md) on a
# short deck (bench_5k with tmax 0.003 s), with stand-ins for the msph
# options it may not have yet: a wrapper around build/bin/msph that takes
# --threads N and --fast (the fast runs append a line to ENERGY, so that
# they differ from the exact ones) and can be told to break things.
# Asserts: the table and its ratios when everything agrees; "n/a (not
# built)" for options msph answers with its usage; "outputs differ: no
# ratio" and exit 1 when an exact run differs; "not deterministic" and
# exit 1 when the fast serial run changes from run to run; exit 1 and a
# message when a program fails.  No timing is asserted.
set -u
. "$(dirname "$0")/tools/common.sh"
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
mkdir -p "$w/decks" "$w/bin"
sed 's/^0.1,0.05\(\s\)/0.003,0.002\1/' "$REPO/inputs/bench/bench_5k.txt" > "$w/decks/bench_short.txt"
ln -s "$BIN/SPHYSICSgen_2D" "$BIN/SPHYSICS_2D" "$w/bin/"
cat > "$w/bin/msph" <<EOS
#!/usr/bin/env bash
a=(); fast=0; t=1
while [ \$# -gt 0 ]; do
  case \$1 in
    --fast|--threads) [ "\${FAKE:-}" = old ] && { echo "usage: msph ..." >&2; exit 2; } ;;&
    --fast) fast=1 ;;
    --threads) t=\$2; shift ;;
    *) a+=("\$1") ;;
  esac; shift
done
"$BIN/msph" "\${a[@]}"; rc=\$?
[ "\${a[0]}" = solve ] && [ -f INDAT ] || exit \$rc
[ \$fast = 1 ] && echo fast >> ENERGY
[ \$fast = 1 ] && [ "\${FAKE:-}" = nondet ] && echo \$RANDOM\$RANDOM\$\$ >> DT
[ \$fast = 0 ] && [ \$t = 2 ] && [ "\${FAKE:-}" = differ ] && echo x >> ENERGY
[ \$t = 2 ] && [ "\${FAKE:-}" = fail ] && exit 3
exit \$rc
EOS
chmod +x "$w/bin/msph"
bench() { OUT=$(FAKE=$1 RUNS=1 SIZES=short BENCH_DECKS="$w/decks" MSPH_BIN="$w/bin" nice bash "$REPO/tests/tools/bench.sh" 2>&1); RC=$?; }
rows() { grep -c "^short .*| $1" <<< "$OUT"; }

bench ok
ratios=$(grep -cE '^short .*\| [0-9.]+ *\| [0-9.]+ *\| [0-9.]+$' <<< "$OUT")
if [ $RC = 0 ] && [ "$ratios" = 5 ] && grep -q 'exact outputs identical (legacy_f, msph exact, msph exact -t 2' <<< "$OUT" &&
   grep -q 'msph fast -t 1 deterministic.*exact ones: differ (first: ENERGY)' <<< "$OUT" &&
   grep -q 'estimate from the configurations' <<< "$OUT" && grep -q '^machine: .*load average before' <<< "$OUT"; then
  pass "all agree: 5 rows with ratios, the checks and the machine line"
else fail "all agree: exit $RC, $ratios rows with ratios: $(tail -12 <<< "$OUT" | tr '\n' ' ')"; fi
bench old
[ $RC = 0 ] && [ "$(rows 'n/a (not built)')" = 3 ] && [ "$(grep -c '^run 1 short' <<< "$OUT")" = 2 ] &&
  pass "msph without --threads/--fast: 3 rows n/a (not built), 2 runs" ||
  fail "msph without the options: exit $RC: $(grep '^short' <<< "$OUT" | tr '\n' ' ')"
bench differ
[ $RC = 1 ] && [ "$(rows 'outputs differ: no ratio')" = 5 ] && grep -q 'ENERGY differs between legacy_f and msph exact -t 2' <<< "$OUT" &&
  pass "an exact run differs: no ratio, exit 1" ||
  fail "an exact run differs: exit $RC: $(grep '^short\|differ' <<< "$OUT" | tr '\n' ' ')"
bench nondet
[ $RC = 1 ] && [ "$(rows 'not deterministic: no ratio')" = 2 ] && grep -q 'fast -t 1 NOT deterministic' <<< "$OUT" &&
  pass "fast -t 1 changes from run to run: no fast ratio, exit 1" ||
  fail "fast not deterministic: exit $RC: $(grep '^short\|determin' <<< "$OUT" | tr '\n' ' ')"
bench fail
[ $RC = 1 ] && grep -q 'msph exact -t 2 failed on bench_short.txt (exit 3)' <<< "$OUT" &&
  pass "a program fails: the message, exit 1" || fail "a program fails: exit $RC: $(tail -3 <<< "$OUT" | tr '\n' ' ')"
exit $FAILED
