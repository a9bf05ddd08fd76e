#!/usr/bin/env bash
# Twins found by name (issue 11 item 5; docs/porting.md): lower-casing a
# legacy_f routine's name (+ -> _) finds its C twin, a module
# src_c/<name>.c or a header twin src_c/<name>.h, or the routine is one of
# the few rows of src_c/twins.tsv, whose C file exists and names the
# routine.  Each twin names its legacy routine in its top comment.  And
# make list-modules lists the three kinds, the modules as make hybrid
# takes them.
set -u
. "$(dirname "$0")/tools/common.sh"
cd "$REPO"
T=src_c/twins.tsv
lower() { echo "$1" | tr 'A-Z+' 'a-z_'; }
n=0; missing=""; unnamed=""
for f in legacy_f/*.f; do
  r=$(basename "$f" .f); m=$(lower "$r"); n=$((n + 1))
  if [ -e "src_c/$m.c" ] || [ -e "src_c/$m.h" ]; then
    t=src_c/$m.c; [ -e "$t" ] || t=src_c/$m.h
    # the twin's top comment names the legacy file
    head -12 "$t" | grep -qF "$r" || unnamed="$unnamed $t($r)"
  elif row=$(awk -F'\t' -v r="$r" '$1 == r' "$T") && [ -n "$row" ]; then
    file=$(cut -f2 <<< "$row"); fn=$(cut -f3 <<< "$row")
    if [ ! -e "$file" ]; then missing="$missing $r(no $file)"
    elif ! grep -qF "$r" "$file"; then unnamed="$unnamed $file($r)"
    elif ! grep -qF "$fn" "$file"; then missing="$missing $r($fn not in $file)"
    fi
  else
    missing="$missing $r"
  fi
done
[ "$n" -gt 80 ] && [ -z "$missing" ] && pass "twins: all $n legacy_f routines have a C twin by name or in $T" ||
  fail "twins: no C twin for:$missing"
[ -z "$unnamed" ] && pass "twins: every twin names its legacy routine" || fail "twins: these twins do not name their legacy routine:$unnamed"
# rows of twins.tsv are legacy routines without a twin of their own name
stale=""
while IFS=$'\t' read -r r file fn why; do
  case $r in '#'*|'') continue;; esac
  [ -e "legacy_f/$r.f" ] || stale="$stale $r(no legacy_f/$r.f)"
  m=$(lower "$r"); { [ -e "src_c/$m.c" ] || [ -e "src_c/$m.h" ]; } && stale="$stale $r(has src_c/$m.*)"
  [ -n "$why" ] || stale="$stale $r(no reason)"
done < "$T"
[ -z "$stale" ] && pass "twins: every row of $T is needed and says why" || fail "twins: stale rows in $T:$stale"

# make list-modules: modules, header twins, the twins.tsv rows
out=$(make -s --no-print-directory list-modules)
mods=$(make -s --no-print-directory print-MODULES)
hdrs=$(make -s --no-print-directory print-HEADER_TWINS)
grep -q "^modules" <<< "$out" && grep -qF "$(echo $mods | cut -d' ' -f1-3)" <<< "$out" && pass "twins: make list-modules lists the modules" || fail "twins: make list-modules: no module line"
want_h=""; for f in legacy_f/*.f; do m=$(lower "$(basename "$f" .f)"); [ ! -e "src_c/$m.c" ] && [ -e "src_c/$m.h" ] && want_h="$want_h $m"; done
[ -n "$want_h" ] && [ "$(echo $hdrs)" = "$(echo $want_h | tr ' ' '\n' | sort | tr '\n' ' ' | sed 's/ $//')" ] && grep -q "^header twins.*pair_dalrymple_2d" <<< "$out" &&
  pass "twins: make list-modules lists the header twins ($(echo $hdrs | wc -w))" || fail "twins: header twins: make says '$hdrs', the tree has '$want_h'"
grep -q "msph_celij_2D.*cell_visit.h" <<< "$out" && pass "twins: make list-modules lists the twins of another name" || fail "twins: make list-modules does not list src_c/twins.tsv"
exit $FAILED
