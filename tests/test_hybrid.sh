#!/usr/bin/env bash
# Incremental porting (issue 4): every module of `make list-modules` ported
# on its own, and all of them together, into SPHYSICS_2D_hybrid must give
# the same bytes as the pure legacy_f run.  Each hybrid runs the short
# decks that exercise its module (inputs/short, see MAP below), with the
# debugging dumps of steps 1 and 10 switched on, and every output file is
# compared with legacy_f's (cmp).  A deck named W<n> (the moving-boundary
# folders W1-W7 of ../shared/sphysics-ref, issues 12, 13) is a run folder made
# from the reference's generator files, and the hybrid's solver files are
# compared with the reference's (which legacy_f reproduces byte for byte,
# tests/test_moving_boundaries.sh).  HYBRID_ONLY="mod ..." checks only
# those modules (and no all-modules hybrid), HYBRID_ONLY=all only the
# all-modules hybrid.
set -u
. "$(dirname "$0")/tools/common.sh"
cd "$REPO"
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
export MSPH_DUMP_STEPS=1,10

# the legacy_f runs every hybrid is compared with (of the short decks
# named; W<n> need none)
run_refs() {
  local k d n
  for k in $*; do
    [ "${k#W}" != "$k" ] && continue
    d=$(ls inputs/short/"$k"_*.txt); n=$(basename "$d" .txt)
    [ -d "$w/ref/$n" ] && continue
    "$REPO/tests/tools/run_case.sh" "$d" "$w/ref/$n" >/dev/null 2>&1 || { fail "legacy_f run of $n"; exit 1; }
  done
}

deck_of() { ls inputs/short/"$1"_*.txt; }
# run_ref_folder W DIR PROG: the solver inputs of reference folder W<n>_* in
# DIR (precision_kind.2D from the deck's last answer), PROG run there
run_ref_folder() {
  local r d=$2 f pf k
  # W<n> is the folder W<n>_*, W<n>/VARIANT a variant inside it
  case $1 in
    */*) r=$(ls -d "$REF/${1%%/*}"_* | head -1)/${1#*/} ;;
    *) r=$(ls -d "$REF/$1"_* | head -1) ;;
  esac
  mkdir -p "$d"
  for f in INDAT IPART gate wavemaker Tsunami_Landslide.txt Floating_Bodies.txt NORMALS.init matlabin; do
    [ -e "$r/$f" ] && cp "$r/$f" "$d/"
  done
  pf=$(awk 'NR == 11 {print $1}' "$r/wavemaker"); [ -n "$pf" ] && [ -e "$r/$pf" ] && cp "$r/$pf" "$d/"
  [ -e "$r/Benchmark_4_run30.txt" ] && cp "$r/Benchmark_4_run30.txt" "$d/"
  chmod -R u+w "$d"
  k=$(grep -v '^[[:space:]]*$' "$r/deck.txt" | tail -1 | awk '{print ($1 == 2) ? 8 : 4}')
  echo "           $k   XZ kind of the solver positions: 4 single, 8 double (deck answer 1 / 2)" > "$d/precision_kind.2D"
  (cd "$d" && "$3" > solve.log 2>&1)
}
# module -> the short decks that exercise it (default: s04 s05)
declare -A MAP=(
  [kernel_gaussian_2d]="s01" [kernel_quadratic_2d]="s02" [kernel_cubic_2d]="s03 s05"
  [kernel_wendland5_2d]="s04 s06" [kernel_2d]="s01 s02 s03 s04"
  [viscosity_artificial_2d]="s01 s04 s11" [viscosity_laminar_2d]="s02 s05 s10"
  [viscosity_laminar_sps_2d]="s03" [viscosity_2d]="s01 s02 s03"
  [step_verlet_2d]="s02 s08" [step_symplectic_2d]="s03 s05 W4" [step_predictor_corrector_2d]="s01 s04 W1"
  [densityfilter_shepard_2d]="s02 s03" [pre_celij_shepard_2d]="s02 s03" [pre_self_shepard_2d]="s02 s03"
  [densityfilter_mls_2d]="s04 s06" [pre_celij_mls_2d]="s04 s09" [pre_self_mls_2d]="s04 s09"
  [lu_decomposition_2d]="s04 s09"
  [celij_bc_monaghan_2d]="s04 s08" [self_bc_monaghan_2d]="s04 s08" [monaghanbc_2d]="s04 s08"
  [read_normals_2d]="s04" [updatenormals_2d]="s04 s08"
  [celij_bc_dalrymple_2d]="s01 s05" [self_bc_dalrymple_2d]="s01 s05"
  [periodicitycorrection_2d]="s05" [ac_periodic_2d]="s05" [check_limits_wrap_2d]="s05"
  [read_restart_2d]="s07 s11" [check_state_2d]="s04 s05 s07" [poute_2d]="s06 s07 s10 s13" [sphysics_2d]="s06 s07" [getdata_2d]="s04 s07 s11 W3"
  [correct_2d]="s03 s04 s10"
  [color_index]="s10 s11" [read_microsph_2d]="s10 s11" [check_dt_microsph_2d]="s10 s11"
  [color_function]="s10 s11" [color_cal_celij]="s10 s11" [color_cal_selfij]="s10 s11"
  [norm_function]="s10 s11" [norm_cal_celij]="s10 s11" [norm_cal_selfij]="s10 s11"
  [div_function]="s10 s11" [div_cal_celij]="s10 s11" [div_cal_selfij]="s10 s11"
  [fcurv_function]="s10 s11" [cohesion_function]="s10 s11" [coh_cal_celij]="s10 s11"
  [coh_cal_selfij]="s10 s11" [adhesion_kernel]="s10 s11" [pair_viscosity_2d]="s10 s11"
  [poute_microsph_2d]="s10 s11"
  [forces_2d]="s04 s05 s10" [cell_pairs_2d]="s04 s05 s10" [celij_2d]="s04 s05 s10 s12"
  [self_2d]="s04 s05 s10 s13" [variable_time_step_2d]="s04 s05 s10 W5 W6"
  [movingobjects_2d]="W1 W3 W5 W7" [movinggate_2d]="W1" [movingpaddle_2d]="W2 W3 W4"
  [read_objects_2d]="s04 W4 W7" [ac_2d]="s04 s05 s12"
  [read_bodies_2d]="s12 s13 W6" [read_wedge_2d]="s14 W7" [movingwedge_2d]="s14 W7"
  [celij_bc_dalrymple_floatingbodies_2d]="s12 W5" [self_bc_dalrymple_floatingbodies_2d]="s12 W5"
  [celij_bc_monaghan_floatingbodies_2d]="s13 W6" [self_bc_monaghan_floatingbodies_2d]="s13 W6"
  [monaghanbc_floatingbodies_2d]="s13 W6" [rigid_body_motion_2d]="s12 s13 W5 W6"
  [celij_bc_monaghan_riemannnonconservative_2d]="s16" [self_bc_monaghan_riemannnonconservative_2d]="s16"
  [riemann_keep_sums_2d]="s16" [check_riemann_2d]="s15 s16" [step_predictor_corrector_conservative_2d]="s15"
  [ac_conservative_2d]="s15 s19" [ac_prepare_conservative_2d]="s15" [correct_conservative_2d]="s15"
  [ini_conservative_2d]="s15" [riemann_save_conservative_2d]="s15 s19" [riemann_state_conservative_2d]="s15 s19"
  [variable_time_step_conservative_2d]="s15 s19" [step_symplectic_conservative_2d]="s19"
  [celij_bc_monaghan_riemannconservative_2d]="s15" [self_bc_monaghan_riemannconservative_2d]="s15"
  [celij_bc_monaghan_floatingbodies_riemannconservative_2d]="s19"
  [self_bc_monaghan_floatingbodies_riemannconservative_2d]="s19"
  [ac_kc_2d]="s17" [ac_kgc_2d]="s18" [pre_celij_kgc_2d]="s18" [pre_self_kgc_2d]="s18"
)

# check_hybrid NAME "MODULES" "DECKS": build, run each deck, compare
check_hybrid() {
  local name=$1 mods=$2 decks=$3 bad="" out=$w/$1
  if ! make -s hybrid HYBRID_NAME="hy_$name" PORTED="$mods" > "$w/$name.build.log" 2>&1; then
    fail "hybrid $name: build failed: $(grep -m1 -iE 'error|undefined' "$w/$name.build.log")"; return
  fi
  for k in $decks; do
    if [ "${k#W}" != "$k" ]; then
      if [ ! -d "$REF" ]; then bad="$bad $k(no $REF)"; continue; fi
      local r
      case $k in
        */*) r=$(ls -d "$REF/${k%%/*}"_* | head -1)/${k#*/} ;;
        *) r=$(ls -d "$REF/$k"_* | head -1) ;;
      esac
      run_ref_folder "$k" "$out/$k" "$BIN/hy_$name" || { bad="$bad $k(run failed)"; continue; }
      local files; files=$(cd "$r" && ls $SOLVER_FILES_GLOB 2>/dev/null)
      local diff; diff=$(cmp_files "$r" "$out/$k" $files)
      [ -n "$diff" ] && bad="$bad $k:$diff"
      continue
    fi
    local d; d=$(deck_of "$k"); local n; n=$(basename "$d" .txt)
    GEN=$BIN/SPHYSICSgen_2D SOLVE=$BIN/hy_$name "$REPO/tests/tools/run_case.sh" "$d" "$out/$n" >/dev/null 2>&1 ||
      { bad="$bad $n(run failed)"; continue; }
    if [ ! -d "$w/ref/$n" ]; then bad="$bad $n(no legacy_f run to compare with)"; continue; fi
    local files; files=$(cd "$w/ref/$n" && ls | grep -v '\.log$')
    local diff; diff=$(cmp_files "$w/ref/$n" "$out/$n" $files)
    [ -n "$diff" ] && bad="$bad $n:$diff"
  done
  rm -f "$BIN/hy_$name"; rm -rf "$out" "$BUILD/hybrid/hy_$name"
  if [ -n "$bad" ]; then fail "hybrid $name: differs from legacy_f:$bad"
  else pass "hybrid $name (decks $decks identical to legacy_f)"; fi
}
BUILD=$REPO/build
export -f check_hybrid deck_of run_ref_folder cmp_files pass fail
export w BIN REPO BUILD REF SOLVER_FILES_GLOB

mods=$(make -s --no-print-directory print-MODULES)
if [ -n "${HYBRID_ONLY:-}" ] && [ "$HYBRID_ONLY" != all ]; then
  run_refs $(for m in $HYBRID_ONLY; do echo "${MAP[$m]:-s04 s05}"; done)
  for m in $HYBRID_ONLY; do echo "$m ${MAP[$m]:-s04 s05}"; done |
    xargs -P 2 -L 1 bash -c 'check_hybrid "$0" "$0" "${*}"'
  exit 0
fi
# the legacy_f runs of every short deck first: the module hybrids and the
# all-modules hybrid are compared with them
run_refs $(for d in inputs/short/*.txt; do basename "$d" | cut -d_ -f1; done)
[ "${HYBRID_ONLY:-}" = all ] ||
  for m in $mods; do echo "$m ${MAP[$m]:-s04 s05}"; done |
    xargs -P 2 -L 1 bash -c 'check_hybrid "$0" "$0" "${*}"'
all_decks="$(for d in inputs/short/*.txt; do basename "$d" | cut -d_ -f1; done | tr '\n' ' ')W1 W2 W3 W4 W5 W6 W7 W10 W11 W13"
check_hybrid all "$mods" "$all_decks"
