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
# -o: missing parents are created (mkdir -p); a folder that cannot be made
# is an error naming it, before anything is written
S01=$REPO/inputs/short/s01_gaussian_pc_artificial.txt
chk "msph run -o creates missing parents" 0 'outputs of' "$BIN/msph" run "$S01" -o new/a/b/c
[ -s "$w/new/a/b/c/PART_0001" ] && [ -s "$w/new/a/b/c/RESTART" ] && pass "msph run -o a/b/c: outputs in a/b/c" || fail "msph run -o a/b/c: no outputs in new/a/b/c"
touch "$w/afile"
chk "msph run -o below a file names the folder" 2 '^msph: afile/b: cannot create the folder' "$BIN/msph" run "$S01" -o afile/b/c
chk "msph run -o onto a file names it" 2 '^msph: afile: cannot create the folder: a file' "$BIN/msph" run "$S01" -o afile
[ -f "$w/afile" ] && [ ! -s "$w/afile" ] && [ ! -e "$w/afile.INDAT" ] && pass "msph run -o onto a file leaves it alone" || fail "msph run -o onto a file changed it"
mkdir -p "$w/ro"; chmod 555 "$w/ro"
if [ "$(id -u)" -ne 0 ]; then
  chk "msph run -o in a read-only folder names it" 2 '^msph: ro/x: cannot create the folder' "$BIN/msph" run "$S01" -o ro/x/y
else
  skip "msph run -o in a read-only folder (root writes anywhere)"
fi
chmod 755 "$w/ro"
exit $FAILED
