# Micro-SPH -- top-level build.  See README.md.
#
#   make            build everything into build/ (legacy_f programs, ...)
#   make run        build, run the default case (inputs/dambreak.txt)
#   make test       build and run the whole test suite
#   make reference  regenerate the stored legacy outputs compare/reference/
#
# Fidelity: no -ffast-math and no FMA contraction anywhere in code that must
# reproduce the legacy bits (spec algorithm.md 16 item 8).

SHELL    := /bin/bash
BUILD    := build
BIN      := $(BUILD)/bin

FC       := gfortran
FFLAGS   := -O2 -g -ffp-contract=off -fno-fast-math -Wall \
            -Wno-unused-dummy-argument -Wno-conversion
OBJCOPY  := objcopy
LD       := ld
CC       := gcc
CFLAGS   := -std=c11 -O2 -g -Wall -Wextra -ffp-contract=off -fno-fast-math
PKGS     := gsl hdf5

.PHONY: all deps run test reference clean legacy_f
.SECONDARY:
all: deps legacy_f

# compare/ (msph-compare) brings its own rules; it adds itself to `all`.
-include compare/compare.mk

deps:
	@tests/ensure_deps.sh

# ---------------------------------------------------------------- legacy_f
# The solver sources are compiled twice, once per XZ kind (the kind_p of
# precision_kind.2D).  The kind-8 objects are merged into one relocatable
# object whose global symbols get the suffix _xz8 (objcopy), so that both
# builds live in one program; the launcher legacy_f/launcher picks one at
# run time from the run folder's precision_kind.2D.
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

$(BUILD)/legacy_f/xz4/%.o: legacy_f/%.f $(LF_INC) $(BUILD)/legacy_f/xz4/precision_kind.2D
	$(FC) $(FFLAGS) -I$(BUILD)/legacy_f/xz4 -Ilegacy_f -c "$<" -o "$@"

$(BUILD)/legacy_f/xz8/%.o: legacy_f/%.f $(LF_INC) $(BUILD)/legacy_f/xz8/precision_kind.2D
	$(FC) $(FFLAGS) -I$(BUILD)/legacy_f/xz8 -Ilegacy_f -c "$<" -o "$@"

# merge + rename: every global symbol S defined by the kind-8 build becomes
# S_xz8 (Fortran name suffix: sub_2d_ -> sub_2d_xz8_).
$(BUILD)/legacy_f/solver_xz8.o: $(LF8_OBJ)
	$(LD) -r -o $@.tmp $(LF8_OBJ)
	nm -g --defined-only $@.tmp | awk 'NF==3 {s=$$3; if (s ~ /_$$/) print s, substr(s,1,length(s)-1) "_xz8_"; else print s, s "_xz8"}' > $@.syms
	$(OBJCOPY) --redefine-syms=$@.syms $@.tmp $@
	rm -f $@.tmp

$(BUILD)/legacy_f/launcher.o: legacy_f/launcher/SPHYSICS_2D_main.f
	@mkdir -p $(@D)
	$(FC) $(FFLAGS) -c $< -o $@

$(BIN)/SPHYSICS_2D: $(BUILD)/legacy_f/launcher.o $(LF4_OBJ) $(BUILD)/legacy_f/solver_xz8.o
	@mkdir -p $(@D)
	$(FC) -o $@ $^

$(BUILD)/gen/%.o: legacy_f/gen/%.f $(GEN_INC)
	@mkdir -p $(@D)
	$(FC) $(FFLAGS) -Ilegacy_f/gen -c $< -o $@

$(BIN)/SPHYSICSgen_2D: $(GEN_OBJ)
	@mkdir -p $(@D)
	$(FC) -o $@ $^

# ---------------------------------------------------------------- running
DECK ?= inputs/dambreak.txt
run: all
	@tests/tools/run_legacy.sh $(DECK) out/$(basename $(notdir $(DECK)))_legacy_f

test: all
	@tests/run_tests.sh

reference: all
	@tests/tools/make_reference.sh

clean:
	rm -rf $(BUILD)
