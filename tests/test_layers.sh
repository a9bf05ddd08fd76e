#!/usr/bin/env bash
# The floors of the C code and the direction of their includes
# (docs/architecture.md "Layers"; Makefile "C port"):
#   compat/io  <-  src_c/state  <-  src_c  <-  compat/bind
#   compat/io  <-  src_c/gen;  compat/io <- compare;  the programs on top.
# 1. every quoted include of every C file resolves to a header of its own
#    floor or of a floor below it (a static map of the tree, independent
#    of the compiler);
# 2. no include reaches out with a path ("../x.h", "compat/x.h");
# 3. the Makefile's include path of each floor refuses a header from
#    above: a file compiled with it that includes one does not compile,
#    and one that includes a header of its own floor does.
set -u
. "$(dirname "$0")/tools/common.sh"
cd "$REPO"
w=$(tmpdir); trap 'rm -rf "$w"' EXIT

# floor -> the folders its files may include from (build/compat/bind/gen:
# the generated bindings, checked when they have been built)
declare -A ALLOW=(
  [compat/io]="compat/io"
  [src_c/state]="src_c/state compat/io"
  [src_c]="src_c src_c/state compat/io"
  [src_c/gen]="src_c/gen compat/io"
  [compat/bind]="compat/bind src_c src_c/state compat/io"
  [compat/bind/manual]="compat/bind/manual compat/bind src_c src_c/state compat/io"
  [build/compat/bind/gen]="compat/bind src_c src_c/state compat/io"
  [compare]="compare compat/io"
  [tests/validate]="tests/validate compare src_c src_c/state compat/io"
)
# the programs over the port and the generator
PROGRAM_ALLOW="src_c src_c/gen src_c/state compat/io"

declare -A HOME_OF
for h in $(find compat src_c compare tests/validate -name '*.h'); do
  b=$(basename "$h"); HOME_OF[$b]+="$(dirname "$h") "
done
bad=0; n=0
for d in "${!ALLOW[@]}"; do
  for f in "$d"/*.[ch]; do
    [ -e "$f" ] || continue
    allow=${ALLOW[$d]}
    [ "$f" = src_c/msph.c ] && allow=$PROGRAM_ALLOW
    while read -r inc; do
      n=$((n + 1))
      case $inc in */*) echo "  $f: #include \"$inc\" names a path"; bad=$((bad + 1)); continue;; esac
      homes=${HOME_OF[$inc]:-}
      [ -z "$homes" ] && continue   # a system header in quotes would be odd, but not ours
      ok=0
      for hdir in $homes; do for a in $allow; do [ "$hdir" = "$a" ] && ok=1; done; done
      [ $ok = 1 ] || { echo "  $f: #include \"$inc\" is in ${homes% }, above $d"; bad=$((bad + 1)); }
    done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$f")
  done
done > "$w/bad.txt"
[ "$n" -gt 300 ] && [ "$bad" = 0 ] && pass "layers: all $n quoted includes go down or stay in their floor" ||
  { cat "$w/bad.txt" | head -20; fail "layers: $bad of $n includes go up or name a path"; }

# 3. the compiler refuses an include from above with each floor's path
try() { # LABEL WANT(ok|refused) INCVAR HEADER [-DMSPH_XZ_KIND=4]
  local label=$1 want=$2 var=$3 hdr=$4; shift 4
  local inc; inc=$(make -s --no-print-directory print-$var)
  [ -n "$inc" ] || { fail "layers: make print-$var is empty"; return; }
  printf '#include "%s"\nint layers_probe;\n' "$hdr" > "$w/probe.c"
  if gcc -std=c11 -fsyntax-only "$@" $inc "$w/probe.c" 2> "$w/cc.err"; then got=ok; else got=refused; fi
  [ $got = $want ] && pass "layers: $label" || fail "layers: $label: $got ($(head -1 "$w/cc.err"))"
}
K=-DMSPH_XZ_KIND=4
try "compat/io finds its own headers"            ok      IO_INC    msph_error.h
try "compat/io cannot include the state"         refused IO_INC    sph_state.h $K
try "compat/io cannot include the port"          refused IO_INC    kernel_2d.h $K
try "src_c/state finds compat/io"                ok      STATE_INC sph_state.h $K
try "src_c/state cannot include the port"        refused STATE_INC sph_pair.h $K
try "the port finds the state"                   ok      PORT_INC  kernel_2d.h $K
try "the port cannot include the bindings"       refused PORT_INC  common_state.h $K
try "the port cannot include the Fortran names"  refused PORT_INC  fortran_names.h
try "the port cannot include the generator"      refused PORT_INC  msph_gen.h
try "the generator finds compat/io"              ok      GENC_INC  gen_state.h
try "the generator cannot include the solver state" refused GENC_INC sph_state.h $K
try "the bindings find the port"                 ok      BIND_INC  common_state.h $K
try "the bindings find the port's modules"       ok      BIND_INC  ac_2d.h $K
exit $FAILED
