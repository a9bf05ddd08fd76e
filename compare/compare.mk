# compare/compare.mk -- build rules of msph-compare (issue 3; included by
# the top-level Makefile, which defines CC, CFLAGS, PKGS, BUILD and BIN).
# Objects go to build/compare/; GSL and HDF5 come from pkg-config.

CMP_SRC  := $(wildcard compare/*.c)
CMP_OBJ  := $(CMP_SRC:compare/%.c=$(BUILD)/compare/%.o)
CMP_HDR  := $(wildcard compare/*.h)
CMP_PKGS := $(filter gsl hdf5,$(PKGS))
CMP_CFLAGS = $(shell pkg-config --cflags $(CMP_PKGS))
CMP_LIBS   = $(shell pkg-config --libs $(CMP_PKGS))

.PHONY: msph-compare
all: $(BIN)/msph-compare
msph-compare: $(BIN)/msph-compare

$(BUILD)/compare/%.o: compare/%.c $(CMP_HDR) compat/io/msph_error.h \
                      compare/compare.mk | $(DEPS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(CMP_CFLAGS) -Icompare $(IO_INC) -c $< -o $@

# the gfortran layouts and the error record come from compat/io/ (one
# implementation for msph, the generator port and msph-compare)
$(BIN)/msph-compare: $(CMP_OBJ) $(BUILD)/compat/io/fortran_format.o \
                     $(BUILD)/compat/io/msph_error.o
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -o $@ $^ $(CMP_LIBS) -lm
