#!/usr/bin/env bash
# wall_treatment adami / morris (issue 16, docs/microsph.md "Wall
# treatment"):
#  1. both generators write the same files for a no-slip deck (a short
#     start-up Couette flow with `wall_treatment morris`, `viscous_eta`)
#     and a hydrostatic box (`wall_treatment adami`);
#  2. SPHYSICS_2D (legacy_f) and msph solve give the same bytes on both;
#  3. the hybrid of the four wall modules (make hybrid) gives legacy_f's
#     bytes on the Couette folder;
#  4. physics, checked against numbers the test computes itself:
#     a. the generator's walls tile the solid: every wall particle of the
#        Couette deck lies at a cell centre outside 0 <= z <= L dz, within
#        4 spacings, and the lid (z > L dz) moves at U, the floor not;
#     b. fluid at rest under gravity: the pressure of every floor wall
#        particle of the first row (z = -dz/2) below the middle half of
#        the box equals the fluid's hydrostatic pressure extrapolated to
#        its depth (the line fitted through the fluid pressures of PART)
#        within 1 % (a legacy wall has p = 0 there; Adami's Eq. 27 with
#        the body-force term left out or of the wrong sign is 5 % off);
#     c. the Couette start-up: after 0.02 s the fluid row next to the
#        plate moves with the series solution within 3 % of its value,
#        and no wall density ratchets (the lid's densities stay within
#        0.1 % of rho0).
set -u
. "$(dirname "$0")/tools/common.sh"
cd "$REPO"
GEN=$BIN/SPHYSICSgen_2D; MSPH=$BIN/msph; SOLVER=$BIN/SPHYSICS_2D
for p in "$GEN" "$MSPH" "$SOLVER"; do
  [ -x "$p" ] || { fail "wall_treatment: $p missing (run make)"; exit 1; }
done
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
FX=$REPO/tests/fixtures/wall_treatment

for n in couette_short hydrostatic; do
  f=$w/gf_$n; c=$w/gc_$n; why=""
  mkdir -p "$f" "$c"
  (cd "$f" && "$GEN" < "$FX/$n.txt" > gen.log 2> gen.err) || why="$why SPHYSICSgen_2D failed: $(head -c 200 "$f/gen.err");"
  (cd "$c" && "$MSPH" gen "$FX/$n.txt" > gen.log 2> gen.err) || why="$why msph gen failed: $(head -c 200 "$c/gen.err");"
  nf=0
  for x in $(ls "$f"); do
    case $x in gen.log|gen.err) continue ;; esac
    nf=$((nf + 1)); cmp -s "$f/$x" "$c/$x" || why="$why $x differs;"
  done
  if [ -z "$why" ]; then pass "wall_treatment gen_$n ($nf identical files)"; else fail "wall_treatment gen_$n:$why"; fi
  why=""
  cp -r "$f" "$w/sf_$n"; cp -r "$f" "$w/sc_$n"
  (cd "$w/sf_$n" && "$SOLVER" > sph.out 2>&1) || why="$why SPHYSICS_2D failed: $(tail -2 "$w/sf_$n/sph.out");"
  (cd "$w/sc_$n" && "$MSPH" solve --quiet > sph.out 2>&1) || why="$why msph solve failed: $(tail -2 "$w/sc_$n/sph.out");"
  nf=0
  for x in $(ls "$w/sf_$n"); do
    case $x in sph.out|gen.log|gen.err) continue ;; esac
    nf=$((nf + 1)); cmp -s "$w/sf_$n/$x" "$w/sc_$n/$x" || why="$why $x differs;"
  done
  ! grep -q "out of limits" "$w/sf_$n/sph.out" || why="$why particles lost;"
  if [ -z "$why" ]; then pass "wall_treatment solve_$n ($nf identical files)"; else fail "wall_treatment solve_$n:$why"; fi
done

# 3. the hybrid of the wall modules
mods="wall_function wall_restore wall_cal_celij wall_cal_selfij"
if make -s hybrid HYBRID_NAME=hy_walls PORTED="$mods" > "$w/hy.log" 2>&1; then
  cp -r "$w/gf_couette_short" "$w/hy"
  why=""
  (cd "$w/hy" && "$BIN/hy_walls" > sph.out 2>&1) || why="$why run failed;"
  for x in $(ls "$w/sf_couette_short"); do
    case $x in sph.out|gen.log|gen.err) continue ;; esac
    cmp -s "$w/sf_couette_short/$x" "$w/hy/$x" || why="$why $x differs;"
  done
  rm -f "$BIN/hy_walls"; rm -rf "$REPO/build/hybrid/hy_walls"
  if [ -z "$why" ]; then pass "wall_treatment hybrid ($mods) identical to legacy_f"; else fail "wall_treatment hybrid:$why"; fi
else
  fail "wall_treatment hybrid: build failed: $(grep -m1 -iE 'error|undefined' "$w/hy.log")"
fi

# 4a. the walls of the Couette deck (IPART: x z u w rho p m; INDAT: np
# line 26, nb line 27); dz = 2.5e-5, L dz = 1e-3, U = 2.5e-5
d=$w/sf_couette_short
nb=$(sed -n 27p "$d/INDAT" | tr -d ' ')
why=$(awk -v nb="$nb" 'NR <= nb {
    dz = 2.5e-5; z = $2 / dz; u = $3
    k = z - 0.5; r = k - (k < 0 ? int(k - 0.5) : int(k + 0.5)); if (r > 1e-6 || r < -1e-6) { print "particle " NR " not at a cell centre (z/dz = " z ")"; exit }
    if (z > 0 && z < 40) { print "particle " NR " inside the channel"; exit }
    if (z < -4 || z > 44) { print "particle " NR " deeper than 4 spacings"; exit }
    if (z > 40 && $1 >= 0 && $1 <= 5e-4 && (u - 2.5e-5 > 1e-11 || 2.5e-5 - u > 1e-11)) { print "lid particle " NR " u = " u; exit }
    if (z < 0 && u != 0) { print "floor particle " NR " u = " u; exit } }
  END { if (nb != 160) print "nb = " nb ", expected 2 x 4 rows x 20" }' "$d/IPART")
if [ -z "$why" ]; then pass "wall_treatment walls tile the solid (nb = $nb)"; else fail "wall_treatment walls: $why"; fi

# 4b. hydrostatic wall pressure (the last PART: x z u w rho p m); the
# floor row z = -dz/2 under 0.125 .. 0.375 mm, the fluid line fit p(z)
d=$w/sf_hydrostatic
nb=$(sed -n 27p "$d/INDAT" | tr -d ' ')
last=$(ls "$d" | grep '^PART_' | tail -1)
res=$(awk -v nb="$nb" 'NR > nb { n++; sz += $2; sp += $6; szz += $2 * $2; szp += $2 * $6 }
  NR <= nb && $2 < 0 && $2 > -2e-5 && $1 > 1.25e-4 && $1 < 3.75e-4 { m++; zw[m] = $2; pw[m] = $6 }
  END { a = (n * szp - sz * sp) / (n * szz - sz * sz); b = (sp - a * sz) / n; worst = 0
        for (k = 1; k <= m; k++) { e = (pw[k] - (a * zw[k] + b)) / (a * zw[k] + b); if (e < 0) e = -e; if (e > worst) worst = e }
        printf "%d %.6f %.6g %.6g", m, worst, a * zw[1] + b, pw[1] }' "$d/$last")
read -r m worst pex pgot <<< "$res"
if [ "${m:-0}" -ge 8 ] && awk -v x="$worst" 'BEGIN { exit !(x <= 0.01) }'; then
  pass "wall_treatment hydrostatic wall pressure (worst of $m floor particles $worst relative; p = $pgot Pa, fluid line $pex Pa)"
else
  fail "wall_treatment hydrostatic wall pressure: $m floor particles, worst relative deviation $worst (p = $pgot Pa, fluid line $pex Pa)"
fi

# 4c. the Couette start-up at the last snapshot: the first row (z = dz/2)
# against the series u = U y/l - sum 2U/(n pi) (-1)^(n+1) sin(n pi y/l)
# exp(-n^2 pi^2 nu t/l^2); the lid's densities
d=$w/sf_couette_short
nb=$(sed -n 27p "$d/INDAT" | tr -d ' ')
last=$(ls "$d" | grep '^PART_' | tail -1)
t=$(tail -1 "$d/DT" | awk '{print $1}')
res=$(awk -v nb="$nb" -v t="$t" 'function ser(y,   s, n, U, l, nu, pi) { U = 2.5e-5; l = 1e-3; nu = 1e-6; pi = 3.141592653589793
      s = U * y / l; for (n = 1; n <= 2000; n++) s -= 2 * U / (n * pi) * ((n % 2) ? 1 : -1) * sin(n * pi * y / l) * exp(-n * n * pi * pi * nu * t / (l * l)); return s }
  NR > nb && $2 > 0.98e-3 && $2 < 1e-3 { n++; su += $3; y = $2 }
  NR <= nb && $2 > 1e-3 { r = $5 / 1000 - 1; if (r < 0) r = -r; if (r > dr) dr = r }
  END { printf "%.6g %.6g %.6g", su / n, ser(y), dr }' "$d/$last")
read -r ugot uex dr <<< "$res"
if awk -v a="$ugot" -v b="$uex" -v d="$dr" 'BEGIN { e = (a - b) / b; if (e < 0) e = -e; exit !(e <= 0.03 && d <= 0.001) }'; then
  pass "wall_treatment Couette start-up (top row u = $ugot, series $uex m/s at t = $t s; lid density within $dr of rho0)"
else
  fail "wall_treatment Couette start-up: top row u = $ugot, series $uex m/s at t = $t s, lid density deviation $dr"
fi
exit ${FAILED:-0}
