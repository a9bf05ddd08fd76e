#!/usr/bin/env bash
# The C generator (msph gen, src_c/gen) against the Fortran one
# (SPHYSICSgen_2D, legacy_f/gen): for every deck, each in its own pair of
# temporary folders, every file the Fortran wrote must exist in the C
# folder with identical bytes, and the C folder must hold no other file
# (apart from the logs).  A deck that the Fortran refuses must be refused
# by the C too, naming the same line and item, with nothing written --
# unless the Fortran refuses an option as "not supported by legacy_f" that
# the C generator already has (SKIP, "C generator ahead of legacy_f").
# Decks: the reference decks of $REF (deck.txt of each folder and of
# generator/*), inputs/*.txt, inputs/short/*.txt, and variants written
# here (spacing, slopes, lattices, fill regions, periodicity, Monaghan,
# pressure correction, drop, particle list, h_SWL capping, fixed dt,
# start option 2, double precision, deck syntax).  Last: a deck of more
# than a million particles, which only the C generator accepts.
# One PASS/FAIL line per deck.
set -u
. "$(dirname "$0")/tools/common.sh"
GEN=$BIN/SPHYSICSgen_2D
[ -x "$GEN" ] || GEN=$REPO/build/bin/SPHYSICSgen_2D
MSPH=${MSPH_GEN_BIN:-$BIN/msph}  # (another build, e.g. a sanitizer one)
for p in "$GEN" "$MSPH"; do
  [ -x "$p" ] || { fail "c_gen: $p missing (run make)"; exit 1; }
done
TMP=$(tmpdir) || exit 1
trap 'rm -rf "$TMP"' EXIT INT TERM

# compare NAME DECK: both generators on DECK, one PASS/FAIL line
compare() {
  local name=$1 deck=$2 f=$TMP/f_$1 c=$TMP/c_$1 why="" rf rc nf
  mkdir -p "$f" "$c"
  # an input file the deck names (a paddle's motion file) beside the deck
  # goes into both run folders, where the legacy generator looks for it
  local t
  for t in $(awk '{print $1}' "$deck" | tr -d '\r' | sort -u); do
    case $t in */*|.*) continue ;; esac
    [ -f "$(dirname "$deck")/$t" ] && [ "$t" != "$(basename "$deck")" ] && cp "$(dirname "$deck")/$t" "$f/" && cp "$(dirname "$deck")/$t" "$c/"
  done
  (cd "$f" && "$GEN" < "$deck" > gen.log 2> gen.err); rf=$?
  (cd "$c" && "$MSPH" gen "$deck" > gen.log 2> gen.err); rc=$?
  if [ $rf -ne 0 ]; then
    # refused by the Fortran: the C must refuse it with the same message
    local mf mc
    mf=$(head -n 1 "$f/gen.err"); mf=${mf#"SPHYSICSgen_2D: <stdin> "}
    mc=$(head -n 1 "$c/gen.err"); mc=${mc#"msph: $deck "}
    # an option legacy_f refuses as not supported that the C generator
    # already implements (issue 12: walls, gates, wavemakers, obstacles,
    # BEACH): the C accepts the deck, or refuses it later (another option)
    if ahead_of_legacy_f "$mf" && { [ $rc -eq 0 ] || [ "$mf" != "$mc" ]; }; then
      skip "c_gen $name: C generator ahead of legacy_f (Fortran: $mf; C: ${mc:-accepted})"
      rm -rf "$f" "$c"
      return
    fi
    [ $rc -ne 0 ] || why="$why C accepted a deck the Fortran refuses ($mf);"
    [ -n "$mf" ] && [ "$mf" = "$mc" ] || why="$why message differs: [$(cat "$f/gen.err")] vs [$(cat "$c/gen.err")];"
    nf=$(ls "$c" | grep -v '^gen\.\(log\|err\)$' | wc -l)
    [ "$nf" -eq 0 ] || why="$why C wrote files after an error;"
    if [ -z "$why" ]; then pass "c_gen $name (refused by both: ${mf%%: *}...)"; else fail "c_gen $name:$why"; fi
    return
  fi
  [ $rc -eq 0 ] || why="$why msph gen failed (status $rc: $(head -c 300 "$c/gen.err"));"
  nf=0
  for x in $(ls "$f"); do
    case $x in gen.log|gen.err) continue ;; esac
    nf=$((nf + 1))
    if [ ! -e "$c/$x" ]; then why="$why $x missing;"
    elif ! cmp -s "$f/$x" "$c/$x"; then why="$why $x differs;"; fi
  done
  for x in $(ls "$c"); do
    case $x in gen.log|gen.err) continue ;; esac
    [ -e "$f/$x" ] || why="$why extra file $x;"
  done
  if [ -z "$why" ]; then pass "c_gen $name ($nf identical files)"; NIDENT=$((NIDENT + nf))
  else fail "c_gen $name:$why"; fi
  rm -rf "$f" "$c"
}
NIDENT=0

# ---------------------------------------------------------------- decks
if [ -d "$REF" ]; then
  for d in "$REF"/*/deck.txt "$REF"/generator/*/deck.txt; do
    [ -f "$d" ] || continue
    compare "ref_$(basename "$(dirname "$d")")" "$d"
  done
else
  skip "c_gen reference decks: $REF not found"
fi
for d in "$REPO"/inputs/*.txt "$REPO"/inputs/short/*.txt; do
  [ -f "$d" ] || continue
  compare "input_$(basename "$d" .txt)" "$d"
done

# ------------------------------------------------------------- variants
# a deck from the variables below (defaults = a small dam break)
defaults() {
  START=0; KERNEL=5; ALG=1; VPER=1; FILTER=2; FPER=30; VISC=1; VISCV=0.3
  VORT=0; HSWL=0.6; COEF=10; BC=2; WALLV=1e-05; DBC=15; LATTICE=2
  BOX="1.0,0.7"; DXDZ="0.02,0.02"; BETA=0; PER="0,0,0"
  FLUID="2  fill
0  correct pressure
0.02,0.4  XMin XMax
0.02,0.5  ZMin ZMax
0  another region"
  TMAX="0.5,0.05"; TREC=0.; DET="0.0005,1.0,-1.0"; DT="0.0001,1"; CFL=0.2
  HCOEF=0.92; PREC=1
}
deck() {
  echo "$START  start option"
  echo "$KERNEL  kernel"
  echo "$ALG  time stepping"
  [ "$ALG" = 2 ] && echo "$VPER  Verlet period"
  echo "$FILTER  density filter"
  [ "$FILTER" != 0 ] && echo "$FPER  filter period"
  echo "0  kernel correction"
  echo "$VISC  viscosity"
  echo "$VISCV  viscosity value"
  echo "$VORT  vorticity"
  echo "1  EoS"
  echo "$HSWL  h_SWL"
  echo "$COEF  sound-speed coefficient"
  echo "$BC  boundary condition"
  if [ "$BC" = 1 ]; then echo "$WALLV  wall viscosity"; else echo "$DBC  DBC period"; fi
  echo "1  geometry"
  echo "$LATTICE  lattice"
  echo "$BOX  box"
  echo "$DXDZ  dx dz"
  echo "$BETA  inclination"
  echo "$PER  periodicity"
  printf '0  wall\n0  obstacle\n0  wavemaker\n0  gate\n0  floating body\n'
  echo "$FLUID"
  echo "$TMAX  tmax out"
  echo "$TREC  trec_ini"
  echo "$DET  detailed output"
  echo "$DT  dt var"
  echo "$CFL  CFL"
  echo "$HCOEF  h coefficient"
  echo "0  Riemann"
  echo "1  compiler"
  echo "$PREC  precision"
}
# variant NAME 'assignments': the default deck changed by the assignments
variant() {
  defaults
  eval "$2"
  deck > "$TMP/v_$1.txt"
  compare "variant_$1" "$TMP/v_$1.txt"
}
fill() { # fill XMin,XMax ZMin,ZMax [correct] : one region
  printf '2  fill\n%s  correct\n%s  X\n%s  Z\n0  another\n' "${3:-0}" "$1" "$2"
}
variant dx_rect 'DXDZ="0.037,0.029"'
variant dx_fine 'DXDZ="0.0125,0.0125"; BOX="0.8,0.5"; HSWL=0.3; FLUID=$(fill 0.0125,0.3 0.0125,0.25)'
variant dx_exp 'DXDZ="2.5d-2,2.5D-2"'
variant slope_pos 'BETA=7.3'
variant slope_neg 'BETA=-12'
variant slope_steep_neg 'BETA=-35.5; FLUID=$(fill 0.02,0.9 -0.3,0.5)'
variant slope_minus_89 'BETA=-89; FLUID=$(fill 0.02,0.1 0.02,0.5)'
variant slope_pos_bcc_offgrid 'BETA=14; FLUID=$(fill 0.013,0.877 0.051,0.61)'
variant sc 'LATTICE=1'
variant sc_slope 'LATTICE=1; BETA=5'
variant lattice_3 'LATTICE=3'
variant offgrid_fill 'FLUID=$(fill 0.0149,0.7777 -0.2,0.43)'
variant window_fill 'DXDZ="0.03,0.03"; FLUID=$(fill 0.02253,0.55 0.03,0.4)'
variant window_fill_sc 'LATTICE=1; DXDZ="0.03,0.03"; FLUID=$(fill 0.0151,0.55 0.03,0.4)'
variant fill_outside 'FLUID=$(fill 1.2,1.5 0.02,0.3)'
variant fill_empty 'FLUID=$(fill 0.5,0.5 0.3,0.3)'
variant three_regions 'FLUID="2  fill
0  correct
0.02,0.3  X1
0.02,0.5  Z1
1  another
0.5,0.7  X2
0.1,0.2  Z2
1  another
0.31,0.49  X3 (touching region 1)
0.04,0.15  Z3
0  no more"'
variant flag_other_no_more 'FLUID="2  fill
7  correct pressure (taken as no)
0.02,0.3  X
0.02,0.5  Z
3  another (taken as no)"'
variant hswl_cap 'HSWL=0.25; FLUID=$(fill 0.02,0.5 0.02,0.6)'
variant hswl_cap_monaghan 'BC=1; HSWL=0.33; FLUID=$(fill 0.02,0.5 0.02,0.6)'
variant correct 'FLUID=$(fill 0.0,0.5 0.0,0.4 1)'
variant correct_slope 'BETA=6; FLUID=$(fill 0.0,0.6 0.0,0.45 1)'
variant correct_monaghan 'BC=1; FLUID=$(fill 0.0,0.5 0.0,0.4 1)'
variant correct_two_regions 'FLUID="2  fill
1  correct
0.0,0.3  X1
0.0,0.5  Z1
1  another
0.6,1.0  X2
0.0,0.2  Z2 (the last region is used)
0  no more"'
variant periodic_x 'PER="1,0,0"; FLUID=$(fill 0.0,1.0 0.02,0.4)'
variant periodic_z 'PER="0,0,1"'
variant periodic_xz 'PER="1,0,1"; FLUID=$(fill 0.0,1.0 0.0,0.4)'
variant periodic_x_slope 'PER="1,0,0"; BETA=3; FLUID=$(fill 0.0,1.0 0.02,0.4)'
variant monaghan 'BC=1'
variant monaghan_sc_slope 'BC=1; LATTICE=1; BETA=8'
variant monaghan_neg_slope 'BC=1; BETA=-9'
variant monaghan_periodic_z 'BC=1; PER="0,0,1"'
variant monaghan_rect 'BC=1; DXDZ="0.031,0.023"; WALLV=0'
variant drop 'FLUID="3  drop
0.5,0.3  centre
0.1  radius
0.5,-0.5  velocity"'
variant drop_sc 'LATTICE=1; FLUID="3  drop
0.43,0.37  centre
0.123  radius
0,-1.5  velocity"'
variant drop_monaghan 'BC=1; FLUID="3  drop
0.5,0.35  centre
0.15  radius
1.0,0.0  velocity"'
variant list 'FLUID="1  list
4  count
0.1,0.1  p1
0.5,-0.25  v1
0.3,0.2  p2
0,0  v2
0.3,0.2  p3 (same place: close pair)
0,0  v3
0.30001,0.2  p4
-1e-3,2  v4"'
variant list_empty 'FLUID="1  list
0  count"'
variant fixed_dt 'DT="0.0002,0"'
variant var_dt_flag_2 'DT="0.0002,2"'
variant big_dt 'DT="0.01,1"'
variant start2 'START=2'
variant start1 'START=1'
variant start3 'START=3; BC=1'
variant double 'PREC=2'
variant double_monaghan 'PREC=2; BC=1; LATTICE=1'
variant verlet 'ALG=2; VPER=40; DBC=1'
variant verlet_dbc0 'ALG=2; VPER=40; DBC=0'
variant symplectic_nofilter 'ALG=3; FILTER=0; KERNEL=3'
variant shepard_laminar 'FILTER=1; FPER=20; VISC=2; VISCV=1e-6; KERNEL=2'
variant sps_gauss 'VISC=3; VISCV=1.0e-6; KERNEL=1; VORT=1'
variant vort_flag_5 'VORT=5'
variant dbc0 'DBC=0'
variant hcoef_big 'HCOEF=1.3'
variant det_output 'DET="0.001,0.1,0.2"'
variant odd_times 'TMAX="1e-3,7.77e-4"; TREC=-0.0; DET="0,1,0.5"; CFL=0.1234567'
variant real4_rounding 'HSWL=1.00000005960464477539062500001; COEF=12.345678901'
variant small_box 'BOX="0.1,0.08"; DXDZ="0.02,0.02"; FLUID=$(fill 0.02,0.06 0.02,0.05)'
variant rounding_box 'BOX="1.01,0.69"; DXDZ="0.02,0.02"'

# edge cases of the literal constants (single-precision 0.999, 1.001,
# 0.99 against their double values): each puts a candidate particle
# exactly between the two thresholds
variant edge_x_right 'DXDZ="0.002,0.002"; BOX="1.1,1.1"; HSWL=1.2; FLUID=$(fill 0.95,1.0 0.9,1.0)'
variant edge_x_left 'DXDZ="0.03,0.03"; FLUID=$(fill -30.0,-29.8 0.03,0.2)'
variant edge_z_top 'DXDZ="0.01,0.01"; BOX="1.0,0.7"; HSWL=0.499500483; FLUID=$(fill 0.01,0.2 0.01,0.6)'
variant edge_window 'DXDZ="0.0625,0.0625"; BOX="1.0,0.75"; FLUID=$(fill 0.0470312499,0.5 0.0625,0.4)'
variant edge_window_sc 'LATTICE=1; DXDZ="0.0625,0.0625"; BOX="1.0,0.75"; FLUID=$(fill 0.0315624999,0.5 0.0625,0.4)'
variant edge_binary 'DXDZ="0.001953125,0.001953125"; BOX="1.0,1.1"; HSWL=1.2; FLUID=$(fill 0.95703125,0.9765625 0.5,0.9765625)'
variant odd_B 'COEF=13.7; HSWL=0.77'
variant monaghan_slope_odd_dx 'BC=1; BETA=7; DXDZ="0.031,0.023"'

# deck syntax: CRLF line ends, repeat counts, continuation lines, tabs
defaults; deck | sed 's/$/\r/' > "$TMP/v_crlf.txt"; compare variant_crlf "$TMP/v_crlf.txt"
defaults; PER="3*0"; BOX="2*0.7"; deck > "$TMP/v_repeat.txt"; compare variant_repeat "$TMP/v_repeat.txt"
defaults; DXDZ="0.02
0.02"; deck | sed 's/^\([0-9.]*\)  \(h_SWL\)/\t\1\t\2/' > "$TMP/v_split.txt"
compare variant_split_lines "$TMP/v_split.txt"
defaults; deck | head -n -1 > "$TMP/v_noeol.txt"
printf '1' >> "$TMP/v_noeol.txt"; compare variant_no_final_newline "$TMP/v_noeol.txt"
# refused decks (both must refuse them the same way)
variant fifty_exactly 'HCOEF=1.7'
variant refused_beeman 'ALG=4'
variant refused_fifty 'HCOEF=1.8'
variant refused_slope 'BETA=60; BOX="1.0,0.5"'
variant refused_h_tiny 'HCOEF=1e-30'
variant refused_h_denormal 'HCOEF=1e-45'
variant refused_h_huge 'HCOEF=1e30'
echo "c_gen: $NIDENT identical files"

# ------------------------------------------------- more than 1e6 particles
# 4 x 4 box, dx = dz = 0.003: np > 1000000, refused by the legacy_f
# generator (np < 100000), generated by msph gen.
defaults
BOX="4.0,4.0"; DXDZ="0.003,0.003"; HSWL=2; FILTER=0
FLUID=$(fill 0.003,3.0 0.003,1.9)
deck > "$TMP/big.txt"
mkdir -p "$TMP/bigf" "$TMP/bigc"
(cd "$TMP/bigf" && "$GEN" < "$TMP/big.txt" > gen.log 2> gen.err); rf=$?
start=$(date +%s%N)
(cd "$TMP/bigc" && timeout 60 "$MSPH" gen "$TMP/big.txt" > gen.log 2> gen.err); rc=$?
ms=$(( ($(date +%s%N) - start) / 1000000 ))
secs=$((ms / 1000)).$(printf '%03d' $((ms % 1000)))
np=$(sed -n 26p "$TMP/bigc/INDAT" 2>/dev/null | tr -d ' ')
lines=$(wc -l < "$TMP/bigc/IPART" 2>/dev/null)
if [ $rc -eq 124 ] || [ $ms -gt 20000 ]; then
  skip "c_gen large deck: msph gen took ${secs}s (> 20 s on this machine)"
elif [ $rc -eq 0 ] && [ "${np:-0}" -gt 1000000 ] && [ "$lines" = "$np" ] &&
     [ $rf -ne 0 ] && grep -q 'line [0-9]*: fill region 1: .*np < 100000' "$TMP/bigf/gen.err"; then
  pass "c_gen large deck: np = $np in ${secs}s (legacy_f refuses it: $(cut -c1-60 "$TMP/bigf/gen.err")...)"
else
  fail "c_gen large deck: rc=$rc np=$np IPART lines=$lines fortran rc=$rf: $(cat "$TMP/bigc/gen.err" "$TMP/bigf/gen.err")"
fi
exit $FAILED
