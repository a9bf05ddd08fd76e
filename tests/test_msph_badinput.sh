#!/usr/bin/env bash
# msph solve on malformed input (the cases of tests/tools/solver_badinput.sh,
# with msph's wording and without the legacy particle limits), then msph's
# command line: unknown options and missing decks.
set -u
"$(dirname "$0")/tools/solver_badinput.sh" msph
. "$(dirname "$0")/tools/common.sh"
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
chk() { # NAME EXPECTED-STATUS REGEX COMMAND...
  local name=$1 st=$2 re=$3; shift 3
  (cd "$w" && "$@" > out.txt 2> err.txt); local rc=$?
  if [ $rc -ne $st ]; then fail "$name: status $rc, want $st ($(head -1 "$w/err.txt"))"
  elif ! grep -qE "$re" "$w/err.txt" "$w/out.txt"; then fail "$name: output does not match '$re': $(head -1 "$w/err.txt")"
  else pass "$name"; fi
}
chk "msph without arguments" 2 'usage: msph' "$BIN/msph"
chk "msph --help" 0 'usage: msph' "$BIN/msph" --help
chk "msph --version" 0 '^msph [0-9]' "$BIN/msph" --version
chk "msph unknown command" 2 'usage: msph' "$BIN/msph" frobnicate
chk "msph gen missing deck" 2 '^msph: .*nosuch.txt' "$BIN/msph" gen nosuch.txt
chk "msph run missing deck" 2 '^msph: nosuch.txt' "$BIN/msph" run nosuch.txt
printf '0\n7\n' > "$w/bad.txt"
chk "msph run bad deck names the deck" 1 '^msph: .*bad.txt line 2: kernel' "$BIN/msph" run bad.txt -o "$w/o"
[ -z "$(ls -A "$w/o" 2>/dev/null)" ] && pass "msph run bad deck writes nothing" || fail "msph run bad deck wrote: $(ls "$w/o")"
exit $FAILED
