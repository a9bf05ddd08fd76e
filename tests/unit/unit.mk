# tests/unit/unit.mk -- the C unit-test programs (make check; make test
# builds them before it runs the suite).  Included by the Makefile, which
# defines the floors' include paths and the objects of the port; flags from
# config.mk (UNIT_CFLAGS: warnings are errors), dependency tracking as
# for the programs.  The scripts tests/test_c_units.sh,
# tests/test_c_fortran_format_more.sh, tests/test_c_deck_reader.sh,
# tests/test_c_fast_io.sh, tests/test_fast_io_gfortran.sh and
# tests/test_state_table.sh only run what is built here (build/tests/).
UT      := $(BUILD)/tests
UT_KIND := $(foreach k,4 8,$(UT)/xz$(k)/test_kernels_eos $(UT)/xz$(k)/test_allpairs \
             $(UT)/xz$(k)/test_msph_allpairs $(UT)/xz$(k)/test_pair_symmetry $(UT)/xz$(k)/common_layout \
             $(UT)/xz$(k)/state_table)
UT_IO   := $(UT)/fortran_format_test $(UT)/fortran_read_test $(UT)/fortran_format_more_test \
           $(UT)/deck_c $(UT)/fast_io_test $(UT)/fast_io_gf
UT_REF  := $(UT)/ref/fortran_format_ref $(UT)/ref/fortran_read_ref $(UT)/ref/fortran_format_more_ref \
           $(UT)/ref/fast_io_gf_ref \
           $(UT)/ref/deck_native $(UT)/ref/tok_native $(UT)/ref/deck_mine
UNIT_PROGS := $(UT_KIND) $(UT_IO) $(UT_REF)

.PHONY: unit-tests check
unit-tests: $(UNIT_PROGS)

# make check: build the unit tests and run them
check: all unit-tests
	@tests/run_tests.sh test_c_

# -- kind-independent: compat/io against gfortran
$(UT)/%.o: tests/unit/%.c | $(DEPS)
	@mkdir -p $(@D)
	$(CC) $(UNIT_CFLAGS) $(CDEPFLAGS) $(IO_INC) -c $< -o $@
$(UT)/deck_c.o: tests/gen/deck_c.c | $(DEPS)
	@mkdir -p $(@D)
	$(CC) $(UNIT_CFLAGS) $(CDEPFLAGS) $(IO_INC) -c $< -o $@
$(UT)/fortran_format_test $(UT)/fortran_format_more_test: $(UT)/$$(@F).o $(BUILD)/compat/io/fortran_format.o
	$(CC) $(UNIT_CFLAGS) -o $@ $^ -lm
$(UT)/fortran_read_test: $(UT)/fortran_read_test.o $(BUILD)/compat/io/fortran_read.o
	$(CC) $(UNIT_CFLAGS) -o $@ $^ -lm
$(UT)/fast_io_test $(UT)/fast_io_gf: $(UT)/$$(@F).o $(BUILD)/compat/io/fortran_format.o $(BUILD)/compat/io/fortran_read.o
	$(CC) $(UNIT_CFLAGS) -o $@ $^ -lm
$(UT)/deck_c: $(UT)/deck_c.o $(BUILD)/compat/io/list_directed.o $(BUILD)/compat/io/msph_error.o
	$(CC) $(UNIT_CFLAGS) -o $@ $^ -lm

# -- the gfortran references (gfortran's own formatting and reading; the
# legacy_f deck reader of the generator)
$(UT)/ref/%: tests/unit/%.f90 | $(DEPS)
	@mkdir -p $(@D)
	$(FC) -O0 -o $@ $<
$(UT)/ref/%: tests/gen/%.f90 | $(DEPS)
	@mkdir -p $(@D)
	$(FC) -O0 -o $@ $<
DECK_MINE_F := tests/gen/deck_mine.f $(addprefix legacy_f/gen/,deck_read.f deck_conv.f deck_nextline.f gen_fail.f fmt_int.f fmt_real.f gen_init.f)
$(UT)/ref/deck_mine: $(DECK_MINE_F) $(GEN_INC) | $(DEPS)
	@mkdir -p $(@D)
	$(FC) $(FFLAGS) -Ilegacy_f/gen -o $@ $(DECK_MINE_F)

# -- per XZ kind: the port's modules (their ordinary code) under test
define unit_rules
$(UT)/xz$(1)/%.o: tests/unit/%.c | $(DEPS)
	@mkdir -p $$(@D)
	$(CC) $(UNIT_CFLAGS) $(CDEPFLAGS) -DMSPH_XZ_KIND=$(1) $(PORT_INC) -c $$< -o $$@
$(UT)/xz$(1)/common_layout_c.o: tests/unit/common_layout.c | $(DEPS)
	@mkdir -p $$(@D)
	$(CC) $(UNIT_CFLAGS) $(CDEPFLAGS) -DMSPH_XZ_KIND=$(1) $(BIND_INC) -c $$< -o $$@
$(UT)/xz$(1)/state_table.o: tests/unit/state_table.c | $(DEPS)
	@mkdir -p $$(@D)
	$(CC) $(UNIT_CFLAGS) $(CDEPFLAGS) -DMSPH_XZ_KIND=$(1) $(BIND_INC) -c $$< -o $$@
$(UT)/xz$(1)/common_layout_f.o: tests/unit/common_layout.f $(LF_INC) $(BUILD)/legacy_f/xz$(1)/precision_kind.2D | $(DEPS)
	@mkdir -p $$(@D)
	$(FC) -O0 -I$(BUILD)/legacy_f/xz$(1) -Ilegacy_f -c $$< -o $$@
$(UT)/xz$(1)/test_kernels_eos: $(UT)/xz$(1)/test_kernels_eos.o \
    $(addprefix $(BUILD)/src_c/xz$(1)/,kernel_gaussian_2d.o kernel_quadratic_2d.o kernel_cubic_2d.o kernel_wendland5_2d.o eos_tait_2d.o)
	$(CC) $(UNIT_CFLAGS) $(OMPFLAGS) -fno-lto -o $$@ $$^ -lm
$(UT)/xz$(1)/test_allpairs: $(UT)/xz$(1)/test_allpairs.o \
    $(filter-out %/msph_solve.o %/msph_checkpoint.o %/celij_2d.o %/self_2d.o,$(call sc_obj,$(1))) $(IO_OBJ)
	$(CC) $(UNIT_CFLAGS) $(OMPFLAGS) -fno-lto -o $$@ $$^ -lm
$(UT)/xz$(1)/test_msph_allpairs: $(UT)/xz$(1)/test_msph_allpairs.o \
    $(filter-out %/msph_solve.o %/msph_checkpoint.o,$(call sc_obj,$(1))) $(IO_OBJ)
	$(CC) $(UNIT_CFLAGS) $(OMPFLAGS) -fno-lto -o $$@ $$^ -lm
$(UT)/xz$(1)/test_pair_symmetry: $(UT)/xz$(1)/test_pair_symmetry.o \
    $(filter-out %/msph_solve.o %/msph_checkpoint.o,$(call sc_obj,$(1))) $(IO_OBJ)
	$(CC) $(UNIT_CFLAGS) $(OMPFLAGS) -fno-lto -o $$@ $$^ -lm
$(UT)/xz$(1)/state_table: $(UT)/xz$(1)/state_table.o
	$(CC) $(UNIT_CFLAGS) -o $$@ $$^
$(UT)/xz$(1)/common_layout: $(UT)/xz$(1)/common_layout_f.o $(UT)/xz$(1)/common_layout_c.o \
    $(BUILD)/compat/bind/xz$(1)/common_state.o $(BUILD)/compat/io/msph_error.o
	$(FC) -o $$@ $$^
endef
$(foreach k,4 8,$(eval $(call unit_rules,$(k))))
