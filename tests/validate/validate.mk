# tests/validate/validate.mk -- make validate (issue 5, docs/validation.md):
# build/bin/msph-validate, the measurements, and the run script that makes
# build/validation/summary.tsv and the plots.  Included by the Makefile.

# msph-validate is part of `all`: make test uses it for the fast rows
# (tests/test_microsph_physics.sh)
all: $(BIN)/msph-validate

VAL_SRC := $(wildcard tests/validate/*.c)
VAL_OBJ := $(VAL_SRC:tests/validate/%.c=$(BUILD)/validate/%.o)

$(BUILD)/validate/%.o: tests/validate/%.c | $(DEPS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(CDEPFLAGS) $(CMP_CFLAGS) -DMSPH_XZ_KIND=4 -Itests/validate -Icompare $(PORT_INC) -c $< -o $@

# the C solver's adhesion kernel (the ordinary code of its fat LTO object),
# msph-compare's readers of the legacy files and the error record
$(BIN)/msph-validate: $(VAL_OBJ) $(BUILD)/src_c/xz4/adhesion_kernel.o \
                      $(BUILD)/compare/legacy_files.o $(BUILD)/compare/util.o \
                      $(BUILD)/compat/io/fortran_format.o \
                      $(BUILD)/compat/io/msph_error.o
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -fno-lto -o $@ $^ $(CMP_LIBS) -lm

.PHONY: validate
validate: all $(BIN)/msph-validate
	@tests/validate/run_validate.sh

-include $(VAL_OBJ:.o=.d)
