#!/usr/bin/env bash
# Generator twins found by name (docs/architecture.md "Generator
# routines"): lower-casing a legacy_f/gen routine's name finds its C twin
# src_c/gen/<name>.c, which defines the function of that name; and every
# src_c/gen/*.c is the twin of a legacy_f/gen routine.  The exceptions are
# the few that existed before issue 12's objects (none may be added):
#   - deck_read, deck_nextline, deck_conv: the list-directed deck reader
#     is compat's, shared with msph's other readers: ld_read,
#     ld_nextline and ld_conv_value in compat/io/list_directed.c;
#   - SPHYSICSgen_2D is a program: its twin sphysicsgen_2d.c defines
#     msph_gen_run (the entry of msph gen), not a function of its name;
#   - gen_log.c has no Fortran routine: it writes what the Fortran writes
#     with write(6,...) (the generator log);
#   - gen_size.c has none either: msph gen's count before it makes
#     (issue 17); SPHYSICSgen_2D keeps the legacy's fixed limit;
#   - the headers hold declarations and the state (gen_state.h mirrors
#     common_gen.2D), no routine: only the listed ones may exist.
set -u
. "$(dirname "$0")/tools/common.sh"
cd "$REPO"
lower() { echo "$1" | tr 'A-Z' 'a-z'; }
# routine <TAB> file <TAB> function, for the routines twinned elsewhere
OTHER="deck_read	compat/io/list_directed.c	ld_read
deck_nextline	compat/io/list_directed.c	ld_nextline
deck_conv	compat/io/list_directed.c	ld_conv_value
SPHYSICSgen_2D	src_c/gen/sphysicsgen_2d.c	msph_gen_run"
C_ONLY="gen_log gen_size"
HEADERS="gen_checks.h gen_deck.h gen_msg.h gen_msph.h gen_particles.h gen_state.h gen_write.h msph_gen.h"

n=0; missing=""; nofunc=""
for f in legacy_f/gen/*.f; do
  r=$(basename "$f" .f); m=$(lower "$r"); n=$((n + 1))
  row=$(awk -F'\t' -v r="$r" '$1 == r' <<< "$OTHER")
  if [ -n "$row" ]; then
    file=$(cut -f2 <<< "$row"); fn=$(cut -f3 <<< "$row")
    [ -e "$file" ] || { missing="$missing $r(no $file)"; continue; }
    grep -qE "^[a-z].*[ *]$fn\(" "$file" || nofunc="$nofunc $r($fn not in $file)"
  elif [ -e "src_c/gen/$m.c" ]; then
    grep -qE "^[a-z].*[ *]$m\(" "src_c/gen/$m.c" || nofunc="$nofunc src_c/gen/$m.c($m)"
  else
    missing="$missing $r"
  fi
done
[ "$n" -gt 60 ] && [ -z "$missing" ] &&
  pass "gen twins: all $n legacy_f/gen routines have a C twin (src_c/gen/<lower-case name>.c; $(wc -l <<< "$OTHER") listed exceptions)" ||
  fail "gen twins: no C twin for:$missing"
[ -z "$nofunc" ] && pass "gen twins: every twin defines the function of its routine's name" ||
  fail "gen twins: the twin does not define its function:$nofunc"

orphan=""
for c in src_c/gen/*.c; do
  m=$(basename "$c" .c)
  case " $C_ONLY " in *" $m "*) continue ;; esac
  ls legacy_f/gen | grep -qix "$m\.f" || orphan="$orphan $c"
done
[ -z "$orphan" ] && pass "gen twins: every src_c/gen/*.c but $C_ONLY.c is the twin of a legacy_f/gen routine" ||
  fail "gen twins: C files without a legacy_f/gen routine:$orphan"
extra=""
for h in src_c/gen/*.h; do
  case " $HEADERS " in *" $(basename "$h") "*) ;; *) extra="$extra $h" ;; esac
done
[ -z "$extra" ] && pass "gen twins: src_c/gen holds only the listed headers" ||
  fail "gen twins: headers not listed (declarations go in the existing ones):$extra"
exit $FAILED
