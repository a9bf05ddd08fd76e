#!/usr/bin/env bash
# Kernel correction KC and kernel-gradient correction KGC (issue 14; spec
# riemann-and-corrections.md 2, 3, 10, 11), through legacy_f's solver and
# msph solve.  1. W10 (KC) and W11 (KGC): every stored solver file
# byte-identical, fort.34 too (the EPART vorticity, not in the solver
# glob), and the note: lines: KGC with dynamic boundaries (11 item 13)
# only in W11, the vorticity copies (11 item 12) in both.  2. The
# corrections matter: W10 without KC and W11 without KGC (INDAT line 40
# = 0) give other PART_0001 bytes.  3. Refusals before any output file:
# INDAT line 40 = 3, and KGC with floating bodies (W5 with line 40 = 2).
set -u
. "$(dirname "$0")/tools/common.sh"
if [ ! -d "$REF" ]; then skip "kernel corrections: $REF not found"; exit 0; fi
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
R10=$REF/W10_box_kernel_correction_kc_verlet_gaussian
R11=$REF/W11_box_kernel_gradient_correction_kgc_symplectic
R5=$REF/W5_box_floating_square_dalrymple
N13='^note: KGC with dynamic boundaries: .*11 item 13\)'
N12='^note: vorticity output: .*11 item 12\)'

# base DIR REFDIR: the solver inputs of a reference folder in DIR
base() {
  local d=$1 r=$2 f
  mkdir -p "$d"
  for f in INDAT IPART gate wavemaker Tsunami_Landslide.txt Floating_Bodies.txt NORMALS.init matlabin; do
    [ -e "$r/$f" ] && cp "$r/$f" "$d/"
  done
  chmod -R u+w "$d"
}

for prog in legacy_f msph; do
  if [ $prog = msph ]; then SOLVE="$BIN/msph solve"; else SOLVE="$BIN/SPHYSICS_2D"; fi
  export SOLVE

  # ---- 1. the references and their note: lines ----
  for fi in "$R10:no13" "$R11:13"; do
    r=${fi%:*}; want=${fi##*:}; fo=$(basename "$r")
    if [ ! -d "$r" ]; then skip "$prog $fo: not in $REF"; continue; fi
    out=$(KEEP=1 TMPDIR=$w "$REPO/tests/tools/check_ref_solver.sh" "$r" "$prog kernel corrections $fo")
    echo "$out" | grep -E '^(PASS|FAIL)'
    echo "$out" | grep -q '^FAIL' && FAILED=1
    d=$(echo "$out" | sed -n 's/^run folder: //p'); log=$d/solve.log
    cmp -s "$r/fort.34" "$d/fort.34" && pass "$prog $fo: fort.34 byte-identical" ||
      fail "$prog $fo: fort.34 differs or is missing"
    n13=$(grep -cE "$N13" "$log"); n12=$(grep -cE "$N12" "$log")
    if [ "$want" = 13 ]; then
      [ "$n13" = 1 ] && pass "$prog $fo: one note: line of 11 item 13" || fail "$prog $fo: $n13 note: lines of 11 item 13"
    else
      [ "$n13" = 0 ] && pass "$prog $fo: no note: line of 11 item 13 (KC)" || fail "$prog $fo: a KGC note: line in a KC run"
    fi
    [ "$n12" = 1 ] && pass "$prog $fo: one note: line of 11 item 12" || fail "$prog $fo: $n12 note: lines of 11 item 12"
    rm -rf "$d"
  done

  # ---- 2. without the correction the bytes differ ----
  for r in "$R10" "$R11"; do
    [ -d "$r" ] || continue
    fo=$(basename "$r"); d=$w/$prog-off-$fo; base "$d" "$r"
    sed -i '40s/.*/           0/' "$d/INDAT"
    # shorten the run to its first snapshot
    out=$(awk 'NR == 32 {printf "%.6g", 1.5*$1}' "$d/INDAT"); sed -i "31s/.*/  $out/" "$d/INDAT"
    if (cd "$d" && $SOLVE > solve.log 2>&1) && [ -s "$d/PART_0001" ]; then
      cmp -s "$r/PART_0001" "$d/PART_0001" && fail "$prog $fo without the correction: PART_0001 unchanged" ||
        pass "$prog $fo without the correction: PART_0001 differs from the reference"
    else
      fail "$prog $fo without the correction: solver failed or wrote no PART_0001: $(tail -1 "$d/solve.log")"
    fi
    rm -rf "$d"
  done

  # ---- 3. refusals ----
  # refused NAME DIR REGEX: the solver stops with a message matching REGEX
  # and writes no solver file
  refused() {
    local name=$1 d=$2 want=$3
    (cd "$d" && $SOLVE > out.txt 2> err.txt); local rc=$?
    local msg; msg=$(cat "$d/err.txt" "$d/out.txt" | grep -m1 -E "$want")
    if [ $rc -eq 0 ]; then fail "$name: exit status 0"; return; fi
    if [ -z "$msg" ]; then fail "$name: no message matching '$want': $(head -1 "$d/err.txt")"; return; fi
    local outs; outs=$(cd "$d" && ls $SOLVER_FILES_GLOB 2>/dev/null | tr '\n' ' ')
    if [ -n "$outs" ]; then fail "$name: output written before the refusal: $outs"; return; fi
    pass "$name: $msg"
  }
  if [ -d "$R10" ]; then
    d=$w/$prog-kc3; base "$d" "$R10"; sed -i '40s/.*/           3/' "$d/INDAT"
    refused "$prog i_kernelcorrection 3" "$d" 'INDAT line 40: i_kernelcorrection: 3: must be 0, 1 \(KC\) or 2 \(KGC\)|INDAT line 40: i_kernelcorrection: must be 0, 1 \(KC\) or 2 \(KGC\)'
  fi
  if [ -d "$R5" ]; then
    d=$w/$prog-kgcfb; base "$d" "$R5"; sed -i '40s/.*/           2/' "$d/INDAT"
    refused "$prog KGC with floating bodies" "$d" 'INDAT line 40: i_kernelcorrection: the kernel-gradient correction with floating bodies is not supported'
  fi
done
exit $FAILED
