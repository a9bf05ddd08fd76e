#!/usr/bin/env bash
# run_msph.sh DECK FOLDER -- make run: runs DECK with msph in FOLDER and
# says where the outputs are.
set -eu
. "$(dirname "$0")/common.sh"
deck=$1; dir=$2
echo "Running $deck with msph in $dir ..."
start=$(date +%s)
rm -rf "$dir"
"$BIN/msph" run "$deck" -o "$dir" > "$dir.log" 2>&1 || { cat "$dir.log" >&2; exit 1; }
mv "$dir.log" "$dir/msph.log"
echo "Done in $(( $(date +%s) - start )) s: $(ls "$dir"/PART_* 2>/dev/null | wc -l) PART files, EPART, DT, ENERGY, RESTART in $dir (log: $dir/msph.log)"
