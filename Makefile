# Micro-SPH -- top-level build.  See README.md.
#
#   make                 build everything into build/
#   make run             build msph, run the default case (inputs/dambreak.txt) with it
#                        (DECK=deck.txt another deck, RUN_DIR=folder another folder)
#   make test            build and run the whole test suite (on every core)
#   make check           build the C unit tests and run them
#   make reference       regenerate the stored legacy outputs compare/reference/
#   make list-modules    every legacy_f routine's C twin (modules, header twins, others)
#   make bindings        write the generated Fortran bindings (build/compat/bind/gen/)
#   make hybrid PORTED="a b"   legacy_f with those modules from src_c
#   make bench           the speed table: legacy_f and msph (exact, threads, fast) on
#                        inputs/bench (SIZES="5k 20k 80k 1250k", RUNS=3; docs/performance.md)
#   make test-sanitize   the C tests under AddressSanitizer + UBSan
#   make test-long       the long checks: the full Case1 through legacy_f and msph,
#                        the fast mode against the exact one over 1 s of dam break
#   make validate        the Micro-SPH validation cases -> build/validation/summary.tsv
#
SHELL    := /bin/bash
BUILD    := build
BIN      := $(BUILD)/bin
include config.mk

.PHONY: all deps run test check unit-tests reference clean legacy_f list-modules hybrid \
        hybrid-objects bindings bench test-sanitize test-long validate
.SECONDARY: $(BUILD)/legacy_f/xz4/precision_kind.2D $(BUILD)/legacy_f/xz8/precision_kind.2D
.SECONDEXPANSION:
# The dependency installer (tests/ensure_deps.sh) is a target of its own:
# make looks for what is missing (ensure_deps.sh --check, a few dpkg and
# PATH look-ups) and runs the installer, before anything is compiled, only
# when something is.
DEPS_MISSING := $(shell tests/ensure_deps.sh --check 2>/dev/null)
DEPS         := $(if $(DEPS_MISSING),deps)

all: legacy_f $(BIN)/msph hybrid-objects

deps:
	@tests/ensure_deps.sh

# Both XZ kinds in one program: the solver sources are compiled once per
# kind; the kind-8 objects are merged into one relocatable object whose
# global symbols get the suffix _xz8 (sub_2d_ -> sub_2d_xz8_, msph_solve ->
# msph_solve_xz8), and the program picks one at run time from the run
# folder's precision_kind.2D (link-time optimisation sections, which would
# keep the old names, are dropped).  The fast mode's two builds are merged
# the same way with the suffixes _fast4 and _fast8.
# $(call xz_merge,OBJECTS,TARGET,SUFFIX); xz8_merge: SUFFIX xz8
define xz_merge
	@mkdir -p $(dir $(2))
	$(LD) -r -o $(2).tmp $(1)
	$(OBJCOPY) -R '.gnu.lto_*' $(2).tmp
	nm -g --defined-only $(2).tmp | awk -v x=$(3) 'NF==3 {s=$$3; if (s ~ /_$$/) print s, substr(s,1,length(s)-1) "_" x "_"; else print s, s "_" x}' > $(2).syms
	$(OBJCOPY) --redefine-syms=$(2).syms $(2).tmp $(2)
	rm -f $(2).tmp
endef
xz8_merge = $(call xz_merge,$(1),$(2),xz8)

# ---------------------------------------------------------------- legacy_f
LF_SRC   := $(wildcard legacy_f/*.f)
LF_INC   := legacy_f/common.2D
LF_NAMES := $(notdir $(LF_SRC:.f=))
LF4_OBJ  := $(LF_NAMES:%=$(BUILD)/legacy_f/xz4/%.o)
LF8_OBJ  := $(LF_NAMES:%=$(BUILD)/legacy_f/xz8/%.o)
GEN_SRC  := $(wildcard legacy_f/gen/*.f)
GEN_OBJ  := $(GEN_SRC:legacy_f/gen/%.f=$(BUILD)/gen/%.o)
GEN_INC  := $(wildcard legacy_f/gen/*.2D)

legacy_f: $(BIN)/SPHYSICS_2D $(BIN)/SPHYSICSgen_2D

$(BUILD)/legacy_f/xz%/precision_kind.2D:
	@mkdir -p $(@D)
	@printf '      integer kind_p\n      parameter (kind_p = %s)\n' $* > $@

$(BUILD)/legacy_f/xz4/%.o: legacy_f/%.f $(LF_INC) $(BUILD)/legacy_f/xz4/precision_kind.2D | $(DEPS)
	$(FC) $(FFLAGS) -I$(BUILD)/legacy_f/xz4 -Ilegacy_f -c "$<" -o "$@"

$(BUILD)/legacy_f/xz8/%.o: legacy_f/%.f $(LF_INC) $(BUILD)/legacy_f/xz8/precision_kind.2D | $(DEPS)
	$(FC) $(FFLAGS) -I$(BUILD)/legacy_f/xz8 -Ilegacy_f -c "$<" -o "$@"

$(BUILD)/legacy_f/solver_xz8.o: $(LF8_OBJ)
	$(call xz8_merge,$(LF8_OBJ),$@)

$(BUILD)/legacy_f/launcher.o: legacy_f/launcher/SPHYSICS_2D_main.f | $(DEPS)
	@mkdir -p $(@D)
	$(FC) $(FFLAGS) -c $< -o $@

$(BIN)/SPHYSICS_2D: $(BUILD)/legacy_f/launcher.o $(LF4_OBJ) $(BUILD)/legacy_f/solver_xz8.o
	@mkdir -p $(@D)
	$(FC) -o $@ $^

$(BUILD)/gen/%.o: legacy_f/gen/%.f $(GEN_INC) | $(DEPS)
	@mkdir -p $(@D)
	$(FC) $(FFLAGS) -Ilegacy_f/gen -c $< -o $@

$(BIN)/SPHYSICSgen_2D: $(GEN_OBJ)
	@mkdir -p $(@D)
	$(FC) -o $@ $^

# ---------------------------------------------------------------- C port
# The C code is in floors that may only include downwards; each floor has
# its own include path, so that an include against the direction does not
# compile (tests/test_layers.sh checks it, docs/architecture.md "Layers"):
#   compat/io      gfortran-identical I/O, formatting, reading, intrinsics,
#                  error records, atomic files: under everything
#   src_c/state    the solver state (sph_state, sph_blocks, xz_kind)
#   src_c          the C port, one module per legacy routine
#   src_c/gen      the generator port (over compat/io only)
#   compat/bind    the Fortran bindings of hybrid builds, over the port
# compare/ and tests/validate/ sit on compat/io (and the port's headers
# for msph-validate); the programs (msph.c) over the port and generator.
IO_INC     := -Icompat/io
STATE_INC  := -Isrc_c/state $(IO_INC)
PORT_INC   := -Isrc_c $(STATE_INC)
GENC_INC   := -Isrc_c/gen $(IO_INC)
PROG_INC   := -Isrc_c -Isrc_c/gen $(STATE_INC)
BIND_INC   := -Icompat/bind $(PORT_INC)

IO_SRC     := $(wildcard compat/io/*.c)
IO_OBJ     := $(IO_SRC:%.c=$(BUILD)/%.o)
COMPAT_OBJ := $(IO_OBJ)
GENC_SRC   := $(wildcard src_c/gen/*.c)
GENC_OBJ   := $(GENC_SRC:%.c=$(BUILD)/%.o)
SC_SRC     := $(filter-out src_c/msph.c,$(wildcard src_c/*.c))
SC_NAMES   := $(notdir $(SC_SRC:.c=))
sc_obj      = $(SC_NAMES:%=$(BUILD)/src_c/xz$(1)/%.o) $(BUILD)/src_c/state/xz$(1)/sph_state.o

$(BUILD)/compat/io/%.o: compat/io/%.c | $(DEPS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(CDEPFLAGS) $(IO_INC) -c $< -o $@

$(BUILD)/src_c/gen/%.o: src_c/gen/%.c | $(DEPS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(CDEPFLAGS) $(GENC_INC) -c $< -o $@

$(BUILD)/src_c/msph.o: src_c/msph.c | $(DEPS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(CDEPFLAGS) $(PROG_INC) -c $< -o $@

# kind-dependent C: src_c modules, compat state files, Fortran interop.
# The solver modules are ordinary objects: hybrid builds link them module
# by module, msph merges each kind's modules into one relocatable object
# (merged_xz* below).  The kernels and viscosities are inlined into the
# pair loops by src_c/sph_combo.h; link-time optimisation, which compiled
# every module twice, is not used since issue 15 (LTOFLAGS, config.mk, is
# empty; it never changed the floating-point arithmetic).
define xz_rules
$(BUILD)/src_c/xz$(1)/%.o: src_c/%.c | $(DEPS)
	@mkdir -p $$(@D)
	$(CC) $$(CFLAGS) $(LTOFLAGS) $(CDEPFLAGS) -DMSPH_XZ_KIND=$(1) $(PORT_INC) -c $$< -o $$@
$(BUILD)/src_c/state/xz$(1)/%.o: src_c/state/%.c | $(DEPS)
	@mkdir -p $$(@D)
	$(CC) $(CFLAGS) $(CDEPFLAGS) -DMSPH_XZ_KIND=$(1) $(STATE_INC) -c $$< -o $$@
$(BUILD)/compat/bind/xz$(1)/%.o: compat/bind/%.c | $(DEPS)
	@mkdir -p $$(@D)
	$(CC) $(CFLAGS) $(CDEPFLAGS) -DMSPH_XZ_KIND=$(1) $(BIND_INC) -c $$< -o $$@
$(BUILD)/compat/bind/gen/xz$(1)/%.o: $(BUILD)/compat/bind/gen/%.c | $(DEPS)
	@mkdir -p $$(@D)
	$(CC) $(CFLAGS) $(CDEPFLAGS) -DMSPH_XZ_KIND=$(1) $(BIND_INC) -c $$< -o $$@
$(BUILD)/compat/bind/manual/xz$(1)/%.o: compat/bind/manual/%.c | $(DEPS)
	@mkdir -p $$(@D)
	$(CC) $(CFLAGS) $(CDEPFLAGS) -DMSPH_XZ_KIND=$(1) $(BIND_INC) -c $$< -o $$@
endef
$(eval $(call xz_rules,4))
$(eval $(call xz_rules,8))

# the threads of the pair visits (cell_pairs_threads_2d.c), of the fast
# mode's gather force pass (forces_gather_2d.c) and of the per-particle
# loops (sph_loop_threads, src_c/state/sph_state.h) are OpenMP: every
# solver module is compiled with it (a module without omp pragmas gets the
# same code); the relocatable links below (-r) must not get -fopenmp,
# which would copy libgomp into them
$(foreach k,4 8,$(SC_NAMES:%=$(BUILD)/src_c/xz$(k)/%.o)): CFLAGS += $(OMPFLAGS)
# the force visits with their pairs prepared in SIMD lanes (LANE_CFLAGS,
# config.mk)
$(foreach k,4 8,$(foreach m,celij_bc_dalrymple_2d self_bc_dalrymple_2d,$(BUILD)/src_c/xz$(k)/$(m).o)): CFLAGS += $(LANE_CFLAGS)

# one kind's solver modules merged into one relocatable object
$(BUILD)/src_c/merged_xz%.o: $(SC_NAMES:%=$(BUILD)/src_c/xz$$*/%.o) $(BUILD)/src_c/state/xz$$*/sph_state.o
	$(LD) -r -o $@ $^

$(BUILD)/src_c/solver_xz8.o: $(BUILD)/src_c/merged_xz8.o
	$(call xz8_merge,$<,$@)

# fast mode (msph solve --fast; docs/performance.md "Fast mode"): per XZ
# kind, the modules of FAST_NAMES (the gather force pass and the
# per-particle loops, where the fast mode spends its time) compiled a
# second time with FAST_CFLAGS (config.mk: FMA contraction, vector code for
# this machine), merged with the exact build's objects of every other
# module (the pair visits the gather pass does not replace, the Micro-SPH
# passes, the readers: they run as in the exact mode, with the fast mode's
# state) and renamed with the suffix _fast4 or _fast8.  Not byte-identical:
# judged against the rounding envelope (tests/test_fast_mode.sh).  The
# other modules are not compiled again: two full solver builds less.
FAST_NAMES := forces_gather_2d cell_pairs_2d cell_pairs_threads_2d ac_2d ac_prepare_2d \
              eos_tait_2d divide_2d correct_2d check_limits_2d check_limits_wrap_2d \
              variable_time_step_2d step_predictor_corrector_2d step_symplectic_2d \
              step_verlet_2d densityfilter_shepard_2d densityfilter_mls_2d \
              lu_decomposition_2d pre_celij_mls_2d pre_self_mls_2d \
              pre_celij_shepard_2d pre_self_shepard_2d
define fast_rules
$(BUILD)/src_c/fast$(1)/%.o: src_c/%.c | $(DEPS)
	@mkdir -p $$(@D)
	$(CC) $(FAST_CFLAGS) $(OMPFLAGS) $$(TARGET_CFLAGS) $(CDEPFLAGS) -DMSPH_XZ_KIND=$(1) $(PORT_INC) -c $$< -o $$@
$(BUILD)/src_c/merged_fast$(1).o: $(FAST_NAMES:%=$(BUILD)/src_c/fast$(1)/%.o) \
        $(patsubst %,$(BUILD)/src_c/xz$(1)/%.o,$(filter-out $(FAST_NAMES),$(SC_NAMES))) $(BUILD)/src_c/state/xz$(1)/sph_state.o
	$(LD) -r -o $$@ $$^
$(BUILD)/src_c/solver_fast$(1).o: $(BUILD)/src_c/merged_fast$(1).o
	$$(call xz_merge,$$<,$$@,fast$(1))
endef
$(eval $(call fast_rules,4))
$(eval $(call fast_rules,8))

# the exact checkpoint (msph solve --checkpoint, --resume;
# docs/checkpoint.md) writes HDF5: only msph_checkpoint.c includes it, and
# only msph links it
HDF5_CFLAGS = $(shell pkg-config --cflags hdf5)
HDF5_LIBS   = $(shell pkg-config --libs hdf5)
$(foreach b,xz4 xz8,$(BUILD)/src_c/$(b)/msph_checkpoint.o): CFLAGS += $(HDF5_CFLAGS)
$(foreach b,fast4 fast8,$(BUILD)/src_c/$(b)/msph_checkpoint.o): TARGET_CFLAGS += $(HDF5_CFLAGS)

$(BIN)/msph: $(BUILD)/src_c/msph.o $(BUILD)/src_c/merged_xz4.o $(BUILD)/src_c/solver_xz8.o \
             $(BUILD)/src_c/solver_fast4.o $(BUILD)/src_c/solver_fast8.o $(GENC_OBJ) $(COMPAT_OBJ)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(OMPFLAGS) -o $@ $^ $(HDF5_LIBS) -lm

# ---------------------------------------------------------------- hybrid
# A module is a legacy_f routine with a C twin of the same name in lower
# case (viscosity_laminar+SPS_2D.f <-> viscosity_laminar_sps_2d.c).
# make hybrid PORTED="a b" builds build/bin/SPHYSICS_2D_hybrid: legacy_f
# with exactly those modules taken from src_c.  Each module's binding
# holds weak definitions in both directions (Fortran calling C, C calling
# Fortran); the link keeps the ones the composition needs (docs/porting.md
# "Bindings").  The bindings are written from one table of the modules'
# signatures, compat/bind/modules.txt, by compat/bind/gen_bindings.awk into
# build/compat/bind/gen/<m>.c, and rewritten when either changes; the few
# that do more than pass arguments are marked manual there and are
# compat/bind/manual/<m>.c.  tests/test_bindings.sh checks the table
# against the modules.
LF_PAIRS   := $(shell for f in $(LF_NAMES); do echo "$$f"; done | awk '{m = tolower($$0); gsub(/\+/, "_", m); print $$0 ":" m}')
MODULES    := $(sort $(filter $(SC_NAMES),$(foreach p,$(LF_PAIRS),$(lastword $(subst :, ,$(p))))))
PORTED     ?=
BAD_PORTED := $(filter-out $(MODULES),$(PORTED))
BIND_TABLE  := compat/bind/modules.txt
BIND_GEN    := compat/bind/gen_bindings.awk
BIND_MANUAL := $(shell awk -v list=manual -f $(BIND_GEN) $(BIND_TABLE))
BIND_GEN_C  := $(patsubst %,$(BUILD)/compat/bind/gen/%.c,$(filter-out $(BIND_MANUAL),$(MODULES)))
bind_obj     = $(foreach m,$(MODULES),$(BUILD)/compat/bind/$(if $(filter $(m),$(BIND_MANUAL)),manual,gen)/xz$(1)/$(m).o)
hy_fortran  = $(foreach p,$(LF_PAIRS),$(if $(filter $(lastword $(subst :, ,$(p))),$(PORTED)),,$(BUILD)/legacy_f/xz$(1)/$(firstword $(subst :, ,$(p))).o))
hy_obj      = $(call hy_fortran,$(1)) $(PORTED:%=$(BUILD)/src_c/xz$(1)/%.o) \
              $(if $(filter cell_pairs_2d,$(PORTED)),$(BUILD)/src_c/xz$(1)/cell_pairs_threads_2d.o $(BUILD)/src_c/xz$(1)/forces_gather_2d.o) \
              $(call bind_obj,$(1)) \
              $(BUILD)/compat/bind/xz$(1)/common_state.o $(BUILD)/src_c/state/xz$(1)/sph_state.o

HYBRID_NAME ?= SPHYSICS_2D_hybrid
HY_DIR      = $(BUILD)/hybrid/$(HYBRID_NAME)

# header twins: legacy_f routines whose C twin is an inline function in
# src_c/<name>.h (no .c): ported together with the modules that call them;
# src_c/twins.tsv: the few whose twin has another name
LF_LOWER     := $(foreach p,$(LF_PAIRS),$(lastword $(subst :, ,$(p))))
HEADER_TWINS := $(sort $(filter-out $(SC_NAMES),$(foreach m,$(LF_LOWER),$(if $(wildcard src_c/$(m).h),$(m)))))

# make list-modules: every legacy_f routine's C twin (the module names alone,
# as make hybrid takes them: make -s print-MODULES)
list-modules:
	@echo "modules (src_c/<name>.c, swappable in make hybrid): $(MODULES)"
	@echo "header twins (src_c/<name>.h, inline, ported with their callers): $(HEADER_TWINS)"
	@awk -F'\t' '!/^#/ && NF >= 3 {printf "%s %s -> %s (%s)", (n++ ? ";" : "twins of another name (src_c/twins.tsv):"), $$1, $$2, $$3} END {print ""}' src_c/twins.tsv

# a module's generated binding, from its row of the table (a static
# pattern rule: make must not chain it to other names)
$(BIND_GEN_C): $(BUILD)/compat/bind/gen/%.c: $(BIND_TABLE) $(BIND_GEN)
	@mkdir -p $(@D)
	awk -v module=$* -f $(BIND_GEN) $(BIND_TABLE) > $@.tmp && mv $@.tmp $@ || { rm -f $@.tmp; exit 1; }

bindings: $(BIND_GEN_C)

# every object a hybrid can need, so that hybrids only link
hybrid-objects: $(BUILD)/legacy_f/launcher.o $(LF4_OBJ) $(LF8_OBJ) $(call sc_obj,4) $(call sc_obj,8) \
                $(foreach k,4 8,$(call bind_obj,$(k)) $(BUILD)/compat/bind/xz$(k)/common_state.o)

hybrid: $(DEPS) $(BUILD)/legacy_f/launcher.o $(call hy_obj,4) $(call hy_obj,8) $(COMPAT_OBJ)
ifneq ($(BAD_PORTED),)
	@echo "make hybrid: not a module: $(BAD_PORTED) (see make list-modules)" >&2; exit 2
endif
	$(call xz8_merge,$(call hy_obj,8),$(HY_DIR)/xz8.o)
	@mkdir -p $(BIN)
	$(FC) -fno-lto $(OMPFLAGS) -o $(BIN)/$(HYBRID_NAME) $(BUILD)/legacy_f/launcher.o $(call hy_obj,4) $(HY_DIR)/xz8.o $(COMPAT_OBJ) -lm
	@echo "built $(BIN)/$(HYBRID_NAME) with C modules: $(if $(PORTED),$(PORTED),none)"

# ---------------------------------------------------------------- compare
# compare/ (msph-compare) brings its own rules; it adds itself to `all`.
-include compare/compare.mk

# ---------------------------------------------------------------- validate
# make validate: the Micro-SPH validation cases (tests/validate/validate.mk)
-include tests/validate/validate.mk

# ---------------------------------------------------------------- unit tests
# make check: the C unit-test programs (tests/unit/unit.mk)
include tests/unit/unit.mk

# ---------------------------------------------------------------- running
# make run [DECK=deck.txt] [RUN_DIR=folder]: the folder's parents are
# created; an older run there is replaced only when the new one succeeds
DECK    ?= inputs/dambreak.txt
RUN_DIR ?= out/$(basename $(notdir $(DECK)))
# (msph only: the program it runs; make builds the rest)
run: $(BIN)/msph
	@tests/tools/run_msph.sh "$(DECK)" "$(RUN_DIR)"

# make test: the build first, on every core (make -j$(NPROC) unless make
# was given -j), then the scripts, run on every core (tests/run_tests.sh,
# JOBS=n to choose; docs/testing.md)
NPROC  := $(shell nproc 2>/dev/null || echo 1)
test:
	@$(MAKE) --no-print-directory $(if $(filter -j%,$(MAKEFLAGS))$(findstring jobserver,$(MAKEFLAGS)),,-j$(NPROC)) all unit-tests
	@tests/run_tests.sh

reference: all
	@tests/tools/make_reference.sh

# the pair counter of make bench (tests/tools/count_pairs.c; bench.sh
# compiles it itself when it is missing)
$(BUILD)/tools/count_pairs: tests/tools/count_pairs.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -o $@ $< -lm

bench: all $(BUILD)/tools/count_pairs
	@$(if $(SIZES),SIZES="$(SIZES)") $(if $(RUNS),RUNS="$(RUNS)") tests/tools/bench.sh

test-sanitize: $(DEPS)
	@tests/tools/sanitize.sh

# the checks too long for make test: the full SPHysics Case1 (18327 steps)
# through legacy_f and msph (tests/long/)
test-long: all
	@tests/long/sphysics_ref_long.sh
	@tests/long/fast_dambreak.sh

clean:
	rm -rf $(BUILD)

-include $(wildcard $(BUILD)/*/*.d $(BUILD)/*/*/*.d $(BUILD)/*/*/*/*.d $(BUILD)/*/*/*/*/*.d)

# make print-VAR: the value of a make variable (tests/test_layers.sh reads
# the floors' include paths this way)
print-%:
	@echo '$($*)'
