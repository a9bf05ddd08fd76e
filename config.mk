# config.mk -- compilers and flags of every build (included by the
# Makefile, compare/compare.mk, tests/validate/validate.mk and
# tests/unit/unit.mk).  Override on the command line: make CC=clang.
#
# Fidelity: no -ffast-math and no FMA contraction anywhere in code that must
# reproduce the legacy bits (spec algorithm.md 16 item 8).

FC        := gfortran
FFLAGS    := -O2 -g -ffp-contract=off -fno-fast-math -Wall \
             -Wno-unused-dummy-argument -Wno-conversion
CC        := gcc
CFLAGS    := -std=c11 -O2 -g -Wall -Wextra -ffp-contract=off -fno-fast-math
CDEPFLAGS  = -MMD -MP
# link-time optimisation of the solver modules: none since issue 15 (the
# pair loops inline their kernels and viscosities through the headers;
# LTO compiled every module twice): see "C port" in the Makefile
LTOFLAGS  :=
# the force visits whose pairs are prepared in SIMD lanes (issue 15,
# src_c/pair_prepare.h pair_lanes_of): the loops over the lanes of a batch
# are vectorised.  None of these flags changes a floating-point result:
# no errno from sqrtf (the pairs' r^2 is never negative), no trapping
# floating-point exceptions assumed (the solver never reads the exception
# flags), and the vectoriser's cost model (SSE2 lanes; square root and
# division are IEEE there, no FMA, no reassociation)
LANE_CFLAGS := -fno-math-errno -fno-trapping-math -fvect-cost-model=dynamic
# OpenMP: the threads of the pair visits (msph --threads, --fast)
OMPFLAGS  := -fopenmp
# fast mode (msph solve --fast): FMA contraction and vector code for the
# machine that builds it; no -ffast-math (the solver's checks of non-finite
# values must keep working).  Never used for the exact build.
FAST_CFLAGS := -std=c11 -O3 -g -Wall -Wextra -march=native -ffp-contract=fast \
               -fno-math-errno -fno-trapping-math
# the unit tests (tests/unit/unit.mk): warnings are errors there
UNIT_CFLAGS = $(CFLAGS) -Werror
OBJCOPY   := objcopy
LD        := ld
# Debian development packages the C code links (pkg-config names)
PKGS      := gsl hdf5
PKG_CFLAGS = $(shell pkg-config --cflags $(PKGS) 2>/dev/null)
PKG_LIBS   = $(shell pkg-config --libs $(PKGS) 2>/dev/null)
