/* fortran_names.h -- how gfortran names the symbols of Fortran routines
 * and COMMON blocks: lower case with one trailing underscore, arguments by
 * reference.  The one place that knows it (the bindings, generated into
 * build/compat/bind/gen/ or in compat/bind/manual/, and
 * compat/bind/common_2d.h use it). */
#ifndef MSPH_FORTRAN_NAMES_H
#define MSPH_FORTRAN_NAMES_H

#define FORTRAN_NAME(lower) lower##_

#endif /* MSPH_FORTRAN_NAMES_H */
