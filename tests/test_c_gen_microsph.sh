#!/usr/bin/env bash
# The Micro-SPH block of the deck (docs/microsph.md, "Deck extension") in
# both generators.  Every deck below starts with a MICRO-SPH ... END
# MICRO-SPH block; SPHYSICSgen_2D (legacy_f/gen) and msph gen (src_c/gen)
# must write the same files, byte for byte, MICROSPH included.  Then
# independent checks of what the block changes:
#   - gravity 0 0: every IPART density is exactly rho0, every pressure 0,
#     every fluid mass m_f*rho0*dx*dz;
#   - c0 given: INDAT line 12 (B) is c0^2 rho0 / 7 (awk, from the deck);
#   - INDAT line 16 is the block's rho0;
#   - MICROSPH holds the values given and the defaults, in its fixed layout;
#   - an empty block changes nothing but adds MICROSPH (its defaults).
# One PASS/FAIL line per deck or check.
set -u
. "$(dirname "$0")/tools/common.sh"
GEN=$BIN/SPHYSICSgen_2D
[ -x "$GEN" ] || GEN=$REPO/build/bin/SPHYSICSgen_2D
MSPH=${MSPH_GEN_BIN:-$BIN/msph}  # (another build, e.g. a sanitizer one)
for p in "$GEN" "$MSPH"; do
  [ -x "$p" ] || { fail "c_gen_microsph: $p missing (run make)"; exit 1; }
done
TMP=$(tmpdir) || exit 1
trap 'rm -rf "$TMP"' EXIT INT TERM

# compare NAME DECK: both generators on DECK (folders $TMP/f_NAME and
# $TMP/c_NAME, kept for the checks); every file identical, MICROSPH there
compare() {
  local name=$1 deck=$2 f=$TMP/f_$1 c=$TMP/c_$1 why="" rf rc nf=0
  mkdir -p "$f" "$c"
  (cd "$f" && "$GEN" < "$deck" > gen.log 2> gen.err); rf=$?
  (cd "$c" && "$MSPH" gen "$deck" > gen.log 2> gen.err); rc=$?
  [ $rf -eq 0 ] || why="$why SPHYSICSgen_2D failed: $(head -c 300 "$f/gen.err");"
  [ $rc -eq 0 ] || why="$why msph gen failed: $(head -c 300 "$c/gen.err");"
  [ -s "$f/MICROSPH" ] || why="$why no MICROSPH;"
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
  if [ -z "$why" ]; then pass "c_gen_microsph $name ($nf identical files)"
  else fail "c_gen_microsph $name:$why"; fi
}

# check NAME COMMAND...: PASS when the command succeeds (its output says why not)
check() {
  local name=$1 out; shift
  if out=$("$@" 2>&1); then pass "c_gen_microsph $name${out:+ ($out)}"
  else fail "c_gen_microsph $name: $out"; fi
}

# the legacy answers, from the variables below (a small laminar box)
defaults() {
  START=0; VISC=2; VISCV=1e-06; HSWL=1.0; COEF=10; BC=2; LATTICE=2
  BOX="1.0,1.0"; DXDZ="0.02,0.02"; PREC=1
  FLUID="2  fill
0  correct pressure
0.0,1.0  XMin XMax
0.0,1.0  ZMin ZMax
0  another region"
}
legacy() {
  echo "$START  start option"
  printf '5  kernel\n1  time stepping\n2  density filter\n30  filter period\n0  kernel correction\n'
  echo "$VISC  viscosity"
  echo "$VISCV  viscosity value"
  printf '0  vorticity\n1  EoS\n'
  echo "$HSWL  h_SWL"
  echo "$COEF  sound-speed coefficient"
  echo "$BC  boundary condition"
  if [ "$BC" = 1 ]; then echo "0.0  wall viscosity"; else echo "15  DBC period"; fi
  echo "1  geometry"
  echo "$LATTICE  lattice"
  echo "$BOX  box"
  echo "$DXDZ  dx dz"
  printf '0  inclination\n0,0,0  periodicity\n0  wall\n0  obstacle\n0  wavemaker\n0  gate\n0  floating body\n'
  echo "$FLUID"
  printf '0.5,0.05  tmax out\n0.  trec_ini\n0.0005,1.0,-1.0  detailed output\n0.0001,1  dt var\n'
  printf '0.2  CFL\n0.92  h coefficient\n0  Riemann\n1  compiler\n'
  echo "$PREC  precision"
}
# block LINE...: MICRO-SPH, the LINEs, END MICRO-SPH
block() {
  echo "MICRO-SPH"
  for l in "$@"; do printf '%s\n' "$l"; done
  echo "END MICRO-SPH"
}

# IPART column k (1 x, 2 z, 3 u, 4 w, 5 rho, 6 p, 7 m) of particles
# FIRST..LAST (7E16.8, fixed columns)
col() { awk -v k="$1" -v a="$2" -v b="$3" 'NR >= a && NR <= b { print substr($0, 16*(k-1)+1, 16) + 0 }' "$4"; }
indat() { sed -n "$1p" "$2" | tr -d ' '; }
# all_eq FILE WANT: every line of FILE (numbers) equals WANT exactly
all_eq() { awk -v w="$2" '$1 != w { bad++ } END { if (NR == 0) { print "no values"; exit 1 } if (bad) { print bad " of " NR " values differ from " w; exit 1 } print NR " values = " w }' "$1"; }
# near A B REL: |A - B| <= REL |B|
near() { awk -v a="$1" -v b="$2" -v r="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; m = b < 0 ? -b : b; if (d <= r * m) { print a " ~ " b; exit 0 } print a " differs from " b; exit 1 }'; }
# microsph FOLDER 'key v1 v2 ...' ...: each MICROSPH line key has those
# values (integers exactly, reals within 1e-7 relative), in the fixed order
microsph() {
  local dir=$1; shift
  awk -v want="$(printf '%s\n' "$@")" '
    BEGIN { n = split(want, w, "\n") }
    { got[NR] = $0 }
    END {
      if (NR != n) { print "MICROSPH has " NR " lines, expected " n; exit 1 }
      for (i = 1; i <= n; i++) {
        m = split(w[i], e, " "); k = split(got[i], g, " ")
        if (k != m || g[1] != e[1]) { print "line " i ": [" got[i] "] for [" w[i] "]"; exit 1 }
        for (j = 2; j <= m; j++) {
          d = g[j] - e[j]; if (d < 0) d = -d; s = e[j] < 0 ? -e[j] : e[j]
          if (d > 1e-7 * s) { print "line " i ": [" got[i] "] for [" w[i] "]"; exit 1 }
        }
      }
      print n " lines as expected"
    }' "$dir/MICROSPH"
}
# hydro FOLDER G ZS: every fluid density is rho0 (1 + rho0 G (ZS - z) / B)^(1/7)
# (B and rho0 from INDAT; within 2e-6 relative)
hydro() {
  local d=$1 a b
  read -r a b <<< "$(fluid "$d")"
  awk -v a="$a" -v b="$b" -v g="$2" -v zs="$3" -v B="$(indat 12 "$d/INDAT")" -v r0="$(indat 16 "$d/INDAT")" '
    NR >= a && NR <= b {
      z = substr($0, 17, 16) + 0; rho = substr($0, 65, 16) + 0
      want = r0 * (1 + r0 * g * (zs - z) / B) ^ (1 / 7)
      e = (rho - want) / want; if (e < 0) e = -e; if (e > emax) emax = e; n++
    }
    END { if (n == 0 || emax > 2e-6) { print n " particles, largest relative error " emax; exit 1 }
          printf "%d particles, largest relative error %.2g\n", n, emax }' "$d/IPART"
}
# same_files A B: every file of folder A (but the logs) is in B, identical
same_files() {
  local x n=0
  for x in $(ls "$1"); do
    case $x in gen.log|gen.err) continue ;; esac
    cmp -s "$1/$x" "$2/$x" || { echo "$x differs"; return 1; }
    n=$((n + 1))
  done
  [ $n -gt 0 ] || { echo "no file"; return 1; }
  echo "$n files identical"
}
# the fluid particles nb+1..np of a folder
fluid() { echo $(( $(indat 27 "$1/INDAT") + 1 )) "$(indat 26 "$1/INDAT")"; }

# -------------------------------------------- 1 x 1 box full, gravity 0 0
defaults
FLUID="2  fill
1  correct pressure (uses the hydrostatic state too)
0.0,1.0  XMin XMax
0.0,1.0  ZMin ZMax
0  another region"
{ block 'phases 2  two fluids' 'rho0 1025' 'region 2 circle 0.5 0.5 0.25  a disc of phase 2' \
    'sigma 1.0' 'gravity 0 0'; legacy; } > "$TMP/g0.txt"
compare g0 "$TMP/g0.txt"
d=$TMP/f_g0; read -r a b <<< "$(fluid "$d")"
col 5 1 "$b" "$d/IPART" > "$TMP/rho"; col 6 1 "$b" "$d/IPART" > "$TMP/p"; col 7 "$a" "$b" "$d/IPART" > "$TMP/m"
check g0_fluid_count test "$((b - a + 1))" -ge 2000
check g0_rho_is_rho0 all_eq "$TMP/rho" 1025
check g0_p_is_0 all_eq "$TMP/p" 0
check g0_mass all_eq "$TMP/m" "$(sort -u "$TMP/m" | head -1)"
check g0_mass_value near "$(head -1 "$TMP/m")" "$(awk 'BEGIN { printf "%.10g", 0.5 * 1025 * 0.02 * 0.02 }')" 1e-7
check g0_indat_rho0 near "$(indat 16 "$d/INDAT")" 1025 1e-7
check g0_microsph microsph "$d" 'nphase 2' 'coloured_phase 1' 'sigma 1' 'eps_n 0.05' \
  'adhesion_model 1' 'gamma 0' 'gravity 0 0' 'body_force 0 0' 'interface_label 0.3 0.5' \
  'viscosity 1e-06 1e-06' 'beta 0 0' 'nregion 1' 'region 2 2 0.5 0.5 0.25 0'
# the same deck with the legacy gravity: the densities grow with depth
{ block 'phases 2' 'rho0 1025' 'region 2 circle 0.5 0.5 0.25'; legacy; } > "$TMP/g981.txt"
compare g981 "$TMP/g981.txt"
check g981_rho_varies test "$(col 5 "$a" "$b" "$TMP/f_g981/IPART" | sort -u | wc -l)" -gt 10

# ---------------------------------------------------------- c0 and rho0
defaults; COEF=17
{ block 'rho0 998.2  kg/m3' 'c0 31.5  m/s'; legacy; } > "$TMP/c0.txt"
compare c0_rho0 "$TMP/c0.txt"
d=$TMP/f_c0_rho0
check c0_B near "$(indat 12 "$d/INDAT")" "$(awk 'BEGIN { printf "%.10g", 31.5 * 31.5 * 998.2 / 7 }')" 1e-6
check c0_indat_rho0 near "$(indat 16 "$d/INDAT")" 998.2 1e-7
check c0_coef_kept near "$(indat 14 "$d/INDAT")" 17 1e-7
check c0_hydrostatic hydro "$d" 9.81 1.0
# without c0, B comes from coef with the block's rho0 (g = 9.81)
{ block 'rho0 998.2'; legacy; } > "$TMP/rho0.txt"
compare rho0_only "$TMP/rho0.txt"
check rho0_B_coef near "$(indat 12 "$TMP/f_rho0_only/INDAT")" "$(awk 'BEGIN { printf "%.10g", 17 * 17 * 998.2 * 9.81 * 1.0 / 7 }')" 1e-6

# ------------------------------------------------- per-phase lists, regions
defaults
{ block 'phases 3' 'coloured_phase 2' 'viscosity 1e-6 2e-6 3e-6  nu per phase' 'beta 0.5 1 2' \
    'gamma 0.1' 'eps_n 0.01' 'adhesion_model 2' 'interface_label 0.2 0.6' 'body_force 2e-4 0' \
    'gravity 0 -1' 'region 2 rect 0.1 0.5 0.1 0.3' 'region 3 circle 0.7 0.3 0.1' \
    'region 2 rect 0 1 0.9 1  touches the box'; legacy; } > "$TMP/lists.txt"
compare lists "$TMP/lists.txt"
check lists_microsph microsph "$TMP/f_lists" 'nphase 3' 'coloured_phase 2' 'sigma 0' 'eps_n 0.01' \
  'adhesion_model 2' 'gamma 0.1' 'gravity 0 -1' 'body_force 2e-4 0' 'interface_label 0.2 0.6' \
  'viscosity 1e-6 2e-6 3e-6' 'beta 0.5 1 2' 'nregion 3' 'region 2 1 0.1 0.5 0.1 0.3' \
  'region 3 2 0.7 0.3 0.1 0' 'region 2 1 0 1 0.9 1'
# one value: viscosity for every phase, beta for the coloured phase only
{ block 'phases 3' 'coloured_phase 2' 'viscosity 4e-6' 'beta 3'; legacy; } > "$TMP/one.txt"
compare one_value "$TMP/one.txt"
check one_value_microsph microsph "$TMP/f_one_value" 'nphase 3' 'coloured_phase 2' 'sigma 0' \
  'eps_n 0.05' 'adhesion_model 1' 'gamma 0' 'gravity 0 -9.81' 'body_force 0 0' \
  'interface_label 0.3 0.5' 'viscosity 4e-6 4e-6 4e-6' 'beta 0 3 0' 'nregion 0'

# ----------------------------------- defaults: an empty block adds MICROSPH
defaults; VISC=1; VISCV=0.3
FLUID="2  fill
1  correct pressure
0.02,0.4  XMin XMax
0.02,0.5  ZMin ZMax
0  another region"
legacy > "$TMP/plain.txt"
{ block; legacy; } > "$TMP/empty.txt"
compare empty_block "$TMP/empty.txt"
mkdir -p "$TMP/plain"; (cd "$TMP/plain" && "$GEN" < "$TMP/plain.txt" > gen.log 2>&1)
check empty_block_same_files same_files "$TMP/plain" "$TMP/f_empty_block"
check empty_block_microsph microsph "$TMP/f_empty_block" 'nphase 1' 'coloured_phase 1' 'sigma 0' \
  'eps_n 0.05' 'adhesion_model 1' 'gamma 0' 'gravity 0 -9.81' 'body_force 0 0' \
  'interface_label 0.3 0.5' 'viscosity 0.3' 'beta 0' 'nregion 0'
check empty_block_layout sh -c "printf '%s\n' ' nphase           1' ' coloured_phase           1' \
  ' sigma   0.00000000    ' ' eps_n   5.00000007E-02' ' adhesion_model           1' ' gamma   0.00000000    ' \
  ' gravity   0.00000000      -9.81000042    ' ' body_force   0.00000000       0.00000000    ' \
  ' interface_label  0.300000012      0.500000000    ' ' viscosity  0.300000012    ' ' beta   0.00000000    ' \
  ' nregion           0' | cmp - '$TMP/f_empty_block/MICROSPH'"
check plain_no_microsph test ! -e "$TMP/plain/MICROSPH"

# ------------------------------------------------------------- deck syntax
defaults
{ printf '\n  \t\n'
  printf '%s\n' '  micro-sph   Micro-SPH options of this case' '# a comment' '! another' '' \
    'Phases,2' 'RHO0 2*1000, equal' 'viscosity 2*1e-6 / 3 4' "SIGMA	0.5	(tab separated)" \
    'region 1, rect, 0, 1, 0, 0.5' 'region 2 CIRCLE 0.5,0.5;0.2 ; comment' 'eps_n 5.0e-2 (times 1/h)' \
    'gamma 1d-3' 'End  Micro-SPH  end of the block'
  legacy; } > "$TMP/syntax.txt"
compare syntax "$TMP/syntax.txt"
check syntax_microsph microsph "$TMP/f_syntax" 'nphase 2' 'coloured_phase 1' 'sigma 0.5' 'eps_n 0.05' \
  'adhesion_model 1' 'gamma 0.001' 'gravity 0 -9.81' 'body_force 0 0' 'interface_label 0.3 0.5' \
  'viscosity 1e-6 1e-6' 'beta 0 0' 'nregion 2' 'region 1 1 0 1 0 0.5' 'region 2 2 0.5 0.5 0.2 0'
sed 's/$/\r/' "$TMP/syntax.txt" > "$TMP/syntax_crlf.txt"
compare syntax_crlf "$TMP/syntax_crlf.txt"
check syntax_crlf_same cmp "$TMP/f_syntax/MICROSPH" "$TMP/f_syntax_crlf/MICROSPH"
# signed zeros and values that print in the exponent form
{ block 'gravity -0 -0' 'body_force -0 1.5e-9' 'sigma 7.25e9'; legacy; } > "$TMP/zeros.txt"
compare signed_zeros "$TMP/zeros.txt"

# ------------------------------------------- other paths of the generator
defaults; BC=1
FLUID="2  fill
1  correct pressure
0.0,0.5  XMin XMax
0.0,0.6  ZMin ZMax
0  another region"
{ block 'gravity 0 -5' 'rho0 1200'; legacy; } > "$TMP/monaghan.txt"
compare monaghan_g5 "$TMP/monaghan.txt"
check monaghan_g5_hydrostatic hydro "$TMP/f_monaghan_g5" 5 0.6
check monaghan_g5_B near "$(indat 12 "$TMP/f_monaghan_g5/INDAT")" "$(awk 'BEGIN { printf "%.10g", 10 * 10 * 1200 * 9.81 * 1.0 / 7 }')" 1e-6
defaults; LATTICE=1
FLUID="3  drop
0.5,0.5  centre
0.2  radius
0,0  velocity"
{ block 'gravity 0 0' 'rho0 1000' 'phases 2' 'region 2 circle 0.5 0.5 0.2'; legacy; } > "$TMP/drop.txt"
compare drop_g0 "$TMP/drop.txt"
d=$TMP/f_drop_g0; read -r a b <<< "$(fluid "$d")"
col 5 "$a" "$b" "$d/IPART" > "$TMP/rho"; col 6 "$a" "$b" "$d/IPART" > "$TMP/p"
check drop_g0_rho all_eq "$TMP/rho" 1000
check drop_g0_p all_eq "$TMP/p" 0
defaults; START=2; PREC=2
FLUID="1  list
2  count
0.3,0.4  p1
0,0  v1
0.6,0.2  p2
0.1,0  v2"
{ block 'gravity 0.5 -3' 'c0 12'; legacy; } > "$TMP/list.txt"
compare list_start2_double "$TMP/list.txt"
exit $FAILED
