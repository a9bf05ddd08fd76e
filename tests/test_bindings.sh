#!/usr/bin/env bash
# The Fortran bindings of hybrid builds (docs/porting.md "Bindings") and
# their table compat/bind/modules.txt, from which
# compat/bind/gen_bindings.awk writes them (the rows marked manual are
# compat/bind/manual/<m>.c):
#  1. the table parses; its rows are exactly the modules (make's MODULES:
#     src_c files named as a legacy_f routine in lower case), and the manual
#     rows exactly the files of compat/bind/manual/;
#  2. every binding compiles, with the Makefile's flags and -Werror, for
#     both XZ kinds: it includes src_c/<m>.h, so a row that disagrees with
#     the C twin's declaration is a compile error (conflicting types),
#     which is checked on purposely wrong rows too;
#  3. every binding object defines exactly two global symbols, both weak:
#     <m> and <m>_;
#  4. the generator refuses malformed rows with the line's number;
#  5. where git has them, the generated bindings compile to objects
#     byte-identical (-g0) to those of the hand-written files they
#     replaced (compat/bind/fortran/<m>.c, before the commit that deleted
#     them; BIND_OLD_REV=rev names another revision).
set -u
. "$(dirname "$0")/tools/common.sh"
cd "$REPO"
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
TABLE=compat/bind/modules.txt
GEN=compat/bind/gen_bindings.awk
CFLAGS_MK=$(make -s --no-print-directory print-CFLAGS)
BIND_INC=$(make -s --no-print-directory print-BIND_INC)
MODULES=$(make -s --no-print-directory print-MODULES)
gen() { awk "$@" -f "$GEN" "$TABLE"; }
words() { tr ' ' '\n' | sed '/^$/d' | sort; }

# 1. the table and the modules
if gen -v list=all > "$w/all.txt" 2> "$w/gen.err"; then
  gen -v list=gen | sort > "$w/gen.txt"; gen -v list=manual | sort > "$w/manual.txt"
  pass "bindings: the table parses ($(wc -l < "$w/all.txt") rows: $(wc -l < "$w/gen.txt") generated, $(wc -l < "$w/manual.txt") manual)"
else
  fail "bindings: the table does not parse: $(head -1 "$w/gen.err")"; exit 1
fi
sort "$w/all.txt" > "$w/rows.txt"
echo "$MODULES" | words > "$w/modules.txt"
[ "$(uniq -d "$w/rows.txt")" = "" ] || fail "bindings: rows listed twice: $(uniq -d "$w/rows.txt" | tr '\n' ' ')"
missing=$(comm -13 "$w/rows.txt" "$w/modules.txt" | tr '\n' ' ')
extra=$(comm -23 "$w/rows.txt" "$w/modules.txt" | tr '\n' ' ')
[ -z "$missing" ] && pass "bindings: every module has a row ($(wc -l < "$w/modules.txt") modules)" ||
  fail "bindings: modules without a row in $TABLE: $missing"
[ -z "$extra" ] && pass "bindings: every row is a module (src_c/<m>.c and a legacy_f routine)" ||
  fail "bindings: rows that are not modules: $extra"
ls compat/bind/manual/*.c 2> /dev/null | sed 's|.*/||; s|\.c$||' | sort > "$w/manual_files.txt"
[ "$(cat "$w/manual.txt")" = "$(cat "$w/manual_files.txt")" ] &&
  pass "bindings: the manual rows are the files of compat/bind/manual/ ($(wc -l < "$w/manual.txt"))" ||
  fail "bindings: manual rows [$(tr '\n' ' ' < "$w/manual.txt")] but compat/bind/manual/ has [$(tr '\n' ' ' < "$w/manual_files.txt")]"

# 2. every binding compiles against its module's header, both kinds
# cc KIND SRC OBJ [FLAGS...]: the Makefile's compile line of a binding
cc_bind() { local k=$1 src=$2 obj=$3; shift 3
  gcc $CFLAGS_MK "$@" -DMSPH_XZ_KIND="$k" $BIND_INC -c "$src" -o "$obj" 2> "$obj.err"; }
mkdir -p "$w/gen" "$w/o4" "$w/o8" "$w/old" "$w/old4" "$w/old8"
bad=""; n=0
while read -r m; do
  gen -v module="$m" > "$w/gen/$m.c" 2> "$w/gen/$m.err" || { bad="$bad $m(not generated: $(head -1 "$w/gen/$m.err"))"; continue; }
  for k in 4 8; do
    n=$((n + 1))
    cc_bind $k "$w/gen/$m.c" "$w/o$k/$m.o" -Werror -g0 ||
      bad="$bad $m(xz$k: $(grep -m1 'error' "$w/o$k/$m.o.err"))"
  done
done < "$w/gen.txt"
while read -r m; do
  for k in 4 8; do
    n=$((n + 1))
    cc_bind $k "compat/bind/manual/$m.c" "$w/o$k/$m.o" -Werror -g0 ||
      bad="$bad $m(manual, xz$k: $(grep -m1 'error' "$w/o$k/$m.o.err"))"
  done
done < "$w/manual.txt"
[ -z "$bad" ] && pass "bindings: all $n bindings (kinds 4 and 8) compile against src_c/<m>.h with -Werror" ||
  fail "bindings: do not compile:$bad"

# a row that disagrees with the header must not compile: a parameter's
# type, the state's constness, the return kind, a missing parameter
wrong() { # LABEL MODULE SED-EXPRESSION
  local label=$1 m=$2 e=$3
  sed "/^$m[[:space:]]/$e" "$TABLE" > "$w/wrong.txt"
  if cmp -s "$TABLE" "$w/wrong.txt"; then fail "bindings: $label: the test's edit of the row of $m changed nothing"; return; fi
  awk -v module="$m" -f "$GEN" "$w/wrong.txt" > "$w/wrong.c" 2> /dev/null ||
    { fail "bindings: $label: the wrong row was not generated"; return; }
  if cc_bind 4 "$w/wrong.c" "$w/wrong.o" -Werror -g0; then
    fail "bindings: $label: compiles although the row disagrees with src_c/$m.h"
  elif grep -q "conflicting types for .$m" "$w/wrong.o.err"; then
    pass "bindings: $label: refused by the compiler (conflicting types for $m)"
  else
    fail "bindings: $label: refused, but not for conflicting types: $(grep -m1 error "$w/wrong.o.err")"
  fi
}
wrong "a parameter of the wrong type"     eos_tait_2d  's/float rho/double rho/'
wrong "a pointer passed by value"         eos_tait_2d  's/float \*pres/float pres/'
wrong "a const state made mutable"         kernel_2d    's/ const / state /'
wrong "a status that is void"             divide_2d    's/ status / void   /'
wrong "a missing parameter"               celij_2d     's/, int lx2$//'

# 3. exactly the two weak symbols <m> and <m>_
bad=""; n=0
for k in 4 8; do
  for o in "$w/o$k"/*.o; do
    [ -e "$o" ] || continue
    m=$(basename "$o" .o); n=$((n + 1))
    got=$(nm -g --defined-only "$o" | awk '{print $2, $3}' | sort | tr '\n' ' ')
    [ "$got" = "W $m W ${m}_ " ] || bad="$bad $m(xz$k: $got)"
  done
done
[ "$n" -gt 0 ] && [ -z "$bad" ] && pass "bindings: each of the $n binding objects defines exactly the weak symbols <m> and <m>_" ||
  fail "bindings: other global symbols than weak <m> and <m>_:$bad"

# 4. malformed rows
refuse() { # LABEL ROW MESSAGE-PART
  { cat "$TABLE"; printf '%s\n' "$2"; } > "$w/bad.txt"
  local line; line=$(wc -l < "$w/bad.txt")
  if awk -v list=all -f "$GEN" "$w/bad.txt" > "$w/bad.out" 2> "$w/bad.err"; then
    fail "bindings: generator accepts $1"
  elif grep -q ":$line: .*$3" "$w/bad.err" && [ ! -s "$w/bad.out" ]; then
    pass "bindings: generator refuses $1 (line $line)"
  else
    fail "bindings: generator refuses $1 without saying '$3' on line $line: $(head -1 "$w/bad.err")"
  fi
}
refuse "a module listed twice"      "ac_2d void state -"                   "listed twice"
refuse "an unknown return kind"     "zz_2d int state -"                    "not void, status or manual"
refuse "an unknown state column"    "zz_2d void mutable -"                 "not state or const"
refuse "a missing parameters column" "zz_2d void state"                    "no parameters column"
refuse "an array parameter"         "zz_2d void state float amat[3][3]"    "manual binding"
refuse "the state as a parameter"   "zz_2d void state struct sph_state *t" "is the state"
refuse "a manual row with columns"  "zz_2d manual state -"                 "no further columns"
if awk -v module=zz_no_such -f "$GEN" "$TABLE" > "$w/none.out" 2> "$w/none.err"; then
  fail "bindings: generator writes a binding for a module without a row"
else
  grep -q "zz_no_such has no row" "$w/none.err" && pass "bindings: generator refuses a module without a row" ||
    fail "bindings: generator refuses a module without a row, saying: $(head -1 "$w/none.err")"
fi

# 5. equal to the hand-written bindings they replaced
if ! git rev-parse --git-dir > /dev/null 2>&1; then
  skip "bindings: no git history to compare with the hand-written bindings"
else
  rev=${BIND_OLD_REV:-$(git log -1 --diff-filter=D --format=%H -- compat/bind/fortran/ac_2d.c 2> /dev/null)}
  [ -n "$rev" ] && [ -z "${BIND_OLD_REV:-}" ] && rev="$rev^"
  if [ -z "$rev" ] || ! git rev-parse -q --verify "$rev^{commit}" > /dev/null; then
    skip "bindings: the hand-written bindings are not in this clone's history"
  else
    same=0; bad=""; gone=0
    while read -r m; do
      git show "$rev:compat/bind/fortran/$m.c" > "$w/old/$m.c" 2> /dev/null || { gone=$((gone + 1)); continue; }
      for k in 4 8; do
        [ -e "$w/o$k/$m.o" ] || continue
        if ! cc_bind $k "$w/old/$m.c" "$w/old$k/$m.o" -g0; then gone=$((gone + 1)); continue; fi
        cmp -s "$w/old$k/$m.o" "$w/o$k/$m.o" && same=$((same + 1)) || bad="$bad $m(xz$k)"
      done
    done < "$w/gen.txt"
    short=$(git rev-parse --short "$rev")
    [ "$same" -gt 0 ] && [ -z "$bad" ] &&
      pass "bindings: $same generated binding objects byte-identical (-g0) to the hand-written ones of $short ($gone not comparable: no such file or it no longer compiles)" ||
      fail "bindings: generated objects differ from the hand-written ones of $short:$bad"
  fi
fi
exit $FAILED
