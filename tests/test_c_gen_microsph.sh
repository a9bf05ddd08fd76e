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
  BOX="1.0,1.0"; DXDZ="0.02,0.02"; PREC=1; PER="0,0,0"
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
  echo "0  inclination"
  echo "$PER  periodicity"
  printf '0  wall\n0  obstacle\n0  wavemaker\n0  gate\n0  floating body\n'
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
# values (integers exactly, reals within 1e-7 relative), in the fixed order;
# with MS_FROM=key only the lines from the first line of that key on
microsph() {
  local dir=$1; shift
  awk -v want="$(printf '%s\n' "$@")" -v from="${MS_FROM:-}" '
    BEGIN { n = split(want, w, "\n"); nr = 0; on = from == "" }
    $1 == from { on = 1 }
    on { got[++nr] = $0 }
    END {
      if (nr != n) { print "MICROSPH has " nr " lines, expected " n; exit 1 }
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
# hydro FOLDER G ZS [SZ]: every fluid density is
# rho0 (1 + rho0 G (ZS - (z - SZ)) / B)^(1/7), i.e. that of the point before
# a fluid_offset SZ (default 0) (B and rho0 from INDAT; within 2e-6 relative)
hydro() {
  local d=$1 a b
  read -r a b <<< "$(fluid "$d")"
  awk -v a="$a" -v b="$b" -v g="$2" -v zs="$3" -v sz="${4:-0}" -v B="$(indat 12 "$d/INDAT")" -v r0="$(indat 16 "$d/INDAT")" '
    NR >= a && NR <= b {
      z = substr($0, 17, 16) - sz; rho = substr($0, 65, 16) + 0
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

# ------------------ geometry keywords: ceiling, cylinder, fluid_offset
# Box 1 x 1, dx = dz = 0.02: N = L = 50.  The container (Dalrymple, spec
# particle-generation.md 3.1) is 2 x 2 x 51 = 204 wall particles and a
# floor of 49 + 50 = 99; x-periodic: no walls, floor 50 + 50.  Every
# expected count and position below is computed here from the layout
# rules of docs/microsph.md, not read back from the generators' logs.
# rows FOLDER A B 'awk condition on x z u w rho p m': PASS when every
# IPART row A..B meets it (and there are B - A + 1 >= 1 rows)
rows() {
  awk -v a="$2" -v b="$3" "NR >= a && NR <= b { n++; x = \$1; z = \$2; u = \$3; w = \$4; rho = \$5; p = \$6; m = \$7
      if (!($4)) { if (!bad) first = NR; bad++ } }
    END { if (n != b - a + 1 || n < 1) { print \"rows \" a \"..\" b \": only \" n \" rows\"; exit 1 }
          if (bad) { print bad \" of rows \" a \"..\" b \" fail (first: row \" first \")\"; exit 1 }
          print \"rows \" a \"..\" b \" ok\" }" "$1/IPART"
}
# ring FOLDER FIRST XC ZC R S: the n = nint(2 pi R/dx) rows from FIRST lie on
# the circle of radius R (within 1e-6) at the angles 2 pi (j + S)/n, j = 0..,
# (within 1e-5 rad), with u = w = 0 (dx = RING_DX, default 0.02)
ring() {
  awk -v a="$2" -v xc="$3" -v zc="$4" -v r="$5" -v s="$6" -v dx="${RING_DX:-0.02}" '
    BEGIN { pi = atan2(0, -1); n = int(2 * pi * r / dx + 0.5); b = a + n - 1 }
    NR >= a && NR <= b {
      j = NR - a; x = $1 - xc; z = $2 - zc; d = sqrt(x * x + z * z) - r
      t = atan2(z, x) - 2 * pi * (j + s) / n; t -= 2 * pi * int(t / (2 * pi) + (t < 0 ? -0.5 : 0.5))
      if (d < 0) d = -d; if (t < 0) t = -t
      if (d > 1e-6 || t > 1e-5 || $3 != 0 || $4 != 0) bad++
      k++ }
    END { if (n < 1 || k != n || bad) { print k + 0 " rows, " bad + 0 " off the ring R = " r; exit 1 }
          print n " points on R = " r }' "$1/IPART"
}
nring() { awk -v r="$1" 'BEGIN { printf "%d", int(2 * atan2(0, -1) * r / 0.02 + 0.5) }'; }
# clear FOLDER XC ZC D: no fluid particle closer than D to (XC, ZC)
clear() {
  local a b; read -r a b <<< "$(fluid "$1")"
  awk -v a="$a" -v b="$b" -v xc="$2" -v zc="$3" -v dmin="$4" '
    NR >= a && NR <= b { x = $1 - xc; z = $2 - zc; d = sqrt(x * x + z * z); if (n++ == 0 || d < m) m = d }
    END { if (n == 0 || m < dmin - 1e-9) { print n " fluid particles, closest " m " < " dmin; exit 1 }
          print n " fluid particles, closest at " m }' "$1/IPART"
}
# ulist FOLDER: the rows whose u is not 0, as "first last count"
ulist() { awk '$3 != 0 { if (!n++) f = NR; l = NR } END { print f + 0, l + 0, n + 0 }' "$1/IPART"; }

# fixed ceiling, SC lattice, the fluid centred in the cells of the cavity
defaults; LATTICE=1
FLUID="2  fill
0  correct pressure
0.0,1.0  XMin XMax
0.0,1.0  ZMin ZMax
0  another region"
{ block 'ceiling 0  a fixed top wall' 'fluid_offset -0.01 -0.01  dx/2, dz/2'; legacy; } > "$TMP/ceil.txt"
compare ceiling_fixed "$TMP/ceil.txt"
d=$TMP/f_ceiling_fixed
check ceiling_fixed_nb test "$(indat 27 "$d/INDAT")" -eq $((204 + 99 + 49 + 50))
check ceiling_fixed_nbf test "$(indat 28 "$d/INDAT")" -eq $((204 + 99 + 49 + 50))
check ceiling_fixed_inner rows "$d" 304 352 'z == 1.0 && (x - (NR - 303) * 0.02) ^ 2 < 1e-16'
check ceiling_fixed_outer rows "$d" 353 402 'z == 1.01 && (x - (NR - 353 + 0.5) * 0.02) ^ 2 < 1e-16'
check ceiling_fixed_state rows "$d" 304 402 'u == 0 && w == 0 && rho == 1000 && p == 0 && (m - 0.2) ^ 2 < 1e-14'
check ceiling_fixed_no_u test "$(ulist "$d")" = "0 0 0"
read -r a b <<< "$(fluid "$d")"
check ceiling_fixed_fluid_count test $((b - a + 1)) -eq 2500
check ceiling_fixed_fluid_cells rows "$d" "$a" "$b" 'x > 0.0099999 && x < 0.9900001 && z > 0.0099999 && z < 0.9900001 && ((x / 0.02 - 0.5) - int(x / 0.02 - 0.5 + 0.5)) ^ 2 < 1e-10 && ((z / 0.02 - 0.5) - int(z / 0.02 - 0.5 + 0.5)) ^ 2 < 1e-10'
check ceiling_fixed_hydrostatic_unshifted hydro "$d" 9.81 1.0 -0.01
MS_FROM=ceiling check ceiling_fixed_microsph microsph "$d" 'ceiling 1 0' 'ncylinder 0' 'fluid_offset -0.01 -0.01'
# the same deck with a moving lid: only u of the ceiling rows changes
sed 's/^ceiling 0 .*/ceiling 0.25  lid velocity/' "$TMP/ceil.txt" > "$TMP/lid.txt"
compare ceiling_moving "$TMP/lid.txt"
check ceiling_moving_u_rows test "$(ulist "$TMP/f_ceiling_moving")" = "304 402 99"
check ceiling_moving_u rows "$TMP/f_ceiling_moving" 304 402 'u == 0.25 && w == 0'
check ceiling_moving_rest_same sh -c "awk 'NR >= 304 && NR <= 402 { \$0 = substr(\$0, 1, 32) \"  0.00000000E+00\" substr(\$0, 49) } { print }' '$TMP/f_ceiling_moving/IPART' | cmp - '$d/IPART'"
MS_FROM=ceiling check ceiling_moving_microsph microsph "$TMP/f_ceiling_moving" 'ceiling 1 0.25' 'ncylinder 0' 'fluid_offset -0.01 -0.01'
# x-periodic: floor and ceiling inner layers i = 1..N
defaults; PER="1,0,0"
{ block 'ceiling -1e-3'; legacy; } > "$TMP/ceilp.txt"
compare ceiling_periodic "$TMP/ceilp.txt"
d=$TMP/f_ceiling_periodic
check ceiling_periodic_nb test "$(indat 27 "$d/INDAT")" -eq $((100 + 100))
check ceiling_periodic_inner rows "$d" 101 150 'z == 1.0 && (x - (NR - 100) * 0.02) ^ 2 < 1e-16 && u == -0.001'
check ceiling_periodic_outer rows "$d" 151 200 'z == 1.01 && (x - (NR - 151 + 0.5) * 0.02) ^ 2 < 1e-16 && u == -0.001'
check ceiling_periodic_u_rows test "$(ulist "$d")" = "101 200 100"

# one cylinder (BCC fill of the whole box): rings, and the fluid is that of
# the deck without the cylinder less the particles within R + dx/2
defaults
{ block 'gravity 0 -2'; legacy; } > "$TMP/nocyl.txt"
{ block 'gravity 0 -2' 'cylinder 0.5 0.5 0.2  centre, radius'; legacy; } > "$TMP/cyl1.txt"
compare no_cylinder "$TMP/nocyl.txt"
compare cylinder_one "$TMP/cyl1.txt"
d=$TMP/f_cylinder_one; n1=$(nring 0.2); n2=$(nring 0.19)
check cylinder_one_counts test "$n1 $n2 $(indat 27 "$d/INDAT")" = "63 60 $((303 + 63 + 60))"
check cylinder_one_ring1 ring "$d" 304 0.5 0.5 0.2 0
check cylinder_one_ring2 ring "$d" $((304 + n1)) 0.5 0.5 0.19 0.5
check cylinder_one_state rows "$d" 304 426 'rho == 1000 && p == 0 && (m - 0.2) ^ 2 < 1e-14'
check cylinder_one_clear clear "$d" 0.5 0.5 0.21
read -r a b <<< "$(fluid "$TMP/f_no_cylinder")"
awk -v a="$a" -v b="$b" 'NR >= a && NR <= b && ($1 - 0.5) ^ 2 + ($2 - 0.5) ^ 2 >= 0.21 ^ 2' "$TMP/f_no_cylinder/IPART" > "$TMP/kept"
read -r a b <<< "$(fluid "$d")"
check cylinder_one_fluid_is_the_rest sh -c "sed -n '${a},${b}p' '$d/IPART' | cmp - '$TMP/kept' && echo \"$((b - a + 1)) fluid rows\""
check cylinder_one_same_container cmp <(head -303 "$d/IPART") <(head -303 "$TMP/f_no_cylinder/IPART")
MS_FROM=ceiling check cylinder_one_microsph microsph "$d" 'ceiling 0 0' 'ncylinder 1' 'cylinder 0.5 0.5 0.2' 'fluid_offset 0 0'
# two cylinders after a ceiling, in deck order
{ block 'cylinder 0.3 0.3 0.1' 'ceiling 0' 'cylinder 0.7,0.6,0.15'; legacy; } > "$TMP/cyl2.txt"
compare cylinder_two "$TMP/cyl2.txt"
d=$TMP/f_cylinder_two
a=$((303 + 99 + 1)); check cylinder_two_ring1a ring "$d" $a 0.3 0.3 0.1 0
a=$((a + $(nring 0.1))); check cylinder_two_ring1b ring "$d" $a 0.3 0.3 0.09 0.5
a=$((a + $(nring 0.09))); check cylinder_two_ring2a ring "$d" $a 0.7 0.6 0.15 0
a=$((a + $(nring 0.15))); check cylinder_two_ring2b ring "$d" $a 0.7 0.6 0.14 0.5
check cylinder_two_nb test "$(indat 27 "$d/INDAT")" -eq $((a + $(nring 0.14) - 1))
check cylinder_two_clear1 clear "$d" 0.3 0.3 0.11
check cylinder_two_clear2 clear "$d" 0.7 0.6 0.16
MS_FROM=ceiling check cylinder_two_microsph microsph "$d" 'ceiling 1 0' 'ncylinder 2' 'cylinder 0.3 0.3 0.1' \
  'cylinder 0.7 0.6 0.15' 'fluid_offset 0 0'

# combined: x-periodic channel, moving lid, a cylinder, shifted SC fluid
defaults; LATTICE=1; PER="1,0,0"
FLUID="2  fill
0  correct pressure
0.0,1.0  XMin XMax
0.0,1.0  ZMin ZMax
0  another region"
{ block 'gravity 0 0' 'body_force 2e-4 0' 'ceiling 0.1' 'cylinder 0.5 0.5 0.1' 'fluid_offset -0.01,-0.01'; legacy; } > "$TMP/comb.txt"
compare combined "$TMP/comb.txt"
d=$TMP/f_combined
check combined_nb test "$(indat 27 "$d/INDAT")" -eq $((200 + $(nring 0.1) + $(nring 0.09)))
check combined_u_rows test "$(ulist "$d")" = "101 200 100"
check combined_ring ring "$d" 201 0.5 0.5 0.1 0
check combined_clear clear "$d" 0.5 0.5 0.11
read -r a b <<< "$(fluid "$d")"
check combined_fluid_inside rows "$d" "$a" "$b" 'x > 0.0099999 && x < 0.9900001 && z > 0.0099999 && z < 0.9900001 && rho == 1000'
MS_FROM=ceiling check combined_microsph microsph "$d" 'ceiling 1 0.1' 'ncylinder 1' 'cylinder 0.5 0.5 0.1' 'fluid_offset -0.01 -0.01'
# the drop and the list go through the same exclusion and offset
defaults; LATTICE=2
FLUID="3  drop
0.5,0.5  centre
0.3  radius
0.1,0  velocity"
{ block 'cylinder 0.5 0.5 0.1' 'fluid_offset 0.005 0'; legacy; } > "$TMP/cdrop.txt"
compare cylinder_drop "$TMP/cdrop.txt"
check cylinder_drop_clear clear "$TMP/f_cylinder_drop" 0.5 0.5 0.11
read -r a b <<< "$(fluid "$TMP/f_cylinder_drop")"
check cylinder_drop_velocity rows "$TMP/f_cylinder_drop" "$a" "$b" 'u == 0.1 && w == 0'
FLUID="1  list
3  count
0.5,0.5  inside the cylinder
1,1
0.2,0.2  kept
0.1,0.2
0.52,0.5  inside
3,3"
{ block 'cylinder 0.5 0.5 0.1' 'fluid_offset 0.001 0.002'; legacy; } > "$TMP/clist.txt"
compare cylinder_list "$TMP/clist.txt"
d=$TMP/f_cylinder_list; read -r a b <<< "$(fluid "$d")"
check cylinder_list_one_left test "$a" -eq "$b"
check cylinder_list_kept rows "$d" "$a" "$b" 'x == 0.201 && z == 0.202 && u == 0.1 && w == 0.2 && rho == 1000 && p == 0'

# the solvers take the geometry: a lid-driven cavity and a cylinder in a
# closed box, a few steps of SPHYSICS_2D (legacy_f) and msph solve on copies
# of the same folder: identical output files, no particle lost, the lid
# keeps its positions and u
SOLVER=$BIN/SPHYSICS_2D
[ -x "$SOLVER" ] || SOLVER=$REPO/build/bin/SPHYSICS_2D
MSPHRUN=$BIN/msph
solve() {
  local name=$1 f=$TMP/sf_$1 c=$TMP/sc_$1 why="" x n=0
  cp -r "$TMP/f_$name" "$f"; cp -r "$TMP/f_$name" "$c"
  (cd "$f" && "$SOLVER" > sph.out 2>&1) || why="$why SPHYSICS_2D failed: $(tail -2 "$f/sph.out");"
  (cd "$c" && "$MSPHRUN" solve --quiet > sph.out 2>&1) || why="$why msph solve failed: $(tail -2 "$c/sph.out");"
  for x in $(ls "$f"); do
    case $x in sph.out|gen.log|gen.err) continue ;; esac
    n=$((n + 1)); cmp -s "$f/$x" "$c/$x" || why="$why $x differs;"
  done
  [ -s "$f/EPART" ] || why="$why no EPART;"
  ! grep -q "out of limits" "$f/sph.out" "$c/sph.out" || why="$why particles lost;"
  if [ -z "$why" ]; then pass "c_gen_microsph solve_$name ($n identical files)"; else fail "c_gen_microsph solve_$name:$why"; fi
}
if [ -x "$SOLVER" ]; then
  defaults; LATTICE=1; VISCV=1e-6; HSWL=1e-3; BOX="1e-3,1e-3"; DXDZ="2.5e-5,2.5e-5"
  FLUID="2  fill
0  correct pressure
0.0,1e-3  XMin XMax
0.0,1e-3  ZMin ZMax
0  another region"
  legacy | sed 's/^0.5,0.05  tmax out/0.004,0.002  tmax out/; s/^0.0001,1  dt var/1e-6,1  dt var/; s/^0.92  h coefficient/1.0  h coefficient/' > "$TMP/tail.txt"
  { block 'gravity 0 0' 'c0 0.1' 'ceiling 1e-3' 'fluid_offset -1.25e-5 -1.25e-5'; cat "$TMP/tail.txt"; } > "$TMP/cavity.txt"
  compare cavity "$TMP/cavity.txt"
  solve cavity
  # rows of the lid: x, z and u of EPART (single precision) equal IPART's
  check cavity_lid_kept sh -c "paste '$TMP/f_cavity/IPART' '$TMP/sf_cavity/EPART' | awk 'NR >= 244 && NR <= 322 { for (k = 1; k <= 3; k++) { d = \$k - \$(k + 7); m = \$k < 0 ? -\$k : \$k; if (d * d > 1e-14 * m * m) bad++ } n++ } END { if (n != 79 || bad) { print bad \" of \" n \" lid values moved\"; exit 1 } print n \" lid rows kept\" }'"
  check cavity_lid_drives sh -c "awk 'NR > 322 && \$2 > 9e-4 { s += \$3; n++ } END { if (!(s / n > 1e-5)) { print \"mean u below the lid \" s / n; exit 1 } print \"mean u below the lid \" s / n }' '$TMP/sf_cavity/EPART'"
  { block 'gravity 0 0' 'c0 0.1' 'cylinder 5e-4 5e-4 1e-4' 'body_force 1e-3 0'; cat "$TMP/tail.txt"; } > "$TMP/cylbox.txt"
  compare cylinder_box "$TMP/cylbox.txt"
  solve cylinder_box
else
  skip "c_gen_microsph solve: $SOLVER missing"
fi
exit $FAILED
