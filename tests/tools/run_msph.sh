#!/usr/bin/env bash
# run_msph.sh DECK FOLDER -- make run: runs DECK with msph in FOLDER and
# says where the outputs are.  The run is made in a staging folder beside
# FOLDER (its parents are created, as mkdir -p would); only a run that
# succeeds replaces FOLDER, so an older run there survives a failed one.
set -eu
. "$(dirname "$0")/common.sh"
[ $# -eq 2 ] || { echo "usage: run_msph.sh DECK FOLDER" >&2; exit 2; }
deck=$1; dir=${2%/}
[ -f "$deck" ] || { echo "make run: $deck: no such deck" >&2; exit 1; }
parent=$(dirname "$dir")
mkdir -p "$parent" 2>/dev/null || { echo "make run: $parent: cannot create the folder" >&2; exit 1; }
echo "Running $deck with msph in $dir ..."
start=$(date +%s)
stage=$(mktemp -d "$parent/.$(basename "$dir").partial.XXXXXX") ||
  { echo "make run: $parent: cannot create a folder there" >&2; exit 1; }
trap 'rm -rf "$stage"' EXIT
if ! "$BIN/msph" run "$deck" -o "$stage/run" > "$stage/msph.log" 2>&1; then
  cat "$stage/msph.log" >&2
  echo "make run: msph failed on $deck; $dir was left as it was" >&2
  exit 1
fi
# the log names the staging folder; name the folder the outputs end in
sed "s|$stage/run|$dir|g" "$stage/msph.log" > "$stage/run/msph.log"
rm -rf "$dir"
mv "$stage/run" "$dir"
echo "Done in $(( $(date +%s) - start )) s: $(ls "$dir"/PART_* 2>/dev/null | wc -l) PART files, EPART, DT, ENERGY, RESTART in $dir (log: $dir/msph.log)"
