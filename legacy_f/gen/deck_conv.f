      subroutine deck_conv(type, val, j, nval, item)
c     ------------------------------------------------------------------
c     Converts one value of the deck (text without separators and
c     without '*') to the target type with gfortran's own list-directed
c     conversion: a REAL*4 target is rounded directly from the decimal
c     text, an integer target rejects a decimal point or an exponent.
c     Non-finite reals (overflow, Inf, NaN) are refused as well.
c     Messages name "value j of nval ('val')", or "value j ('val')" when
c     nval is 0 (a value of the Micro-SPH block, msph_conv).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*1 type
      character*(*) val, item
      integer j, nval, ios, lv, ival
      real rval
      double precision dval
      character*80 what
      character*28 hint

      lv = len_trim(val)
      if (lv .gt. 40) lv = 40
      if (nval .gt. 0) then
         what = 'value '//trim(fmt_int(j))//' of '//
     &        trim(fmt_int(nval))//' ('''//val(1:lv)//''')'
         hint = 'this answer must be written'
      else
         what = 'value '//trim(fmt_int(j))//' ('''//val(1:lv)//''')'
         hint = 'write it'
      endif
      dk_ln(j) = dk_lineno
      if (index(val, '*') .gt. 0) goto 90
      if (type .eq. 'I') then
         read(val, *, iostat=ios) ival
         if (ios .ne. 0) then
            read(val, *, iostat=ios) dval
            if (ios .eq. 0) call gen_fail(dk_lineno, item,
     &           trim(what)//' is not an integer: '//trim(hint)//
     &           ' without decimal point or exponent '//
     &           '(or the integer is out of range)')
            goto 90
         endif
         dk_vi(j) = ival
      else if (type .eq. 'R') then
         read(val, *, iostat=ios) rval
         if (ios .ne. 0) goto 90
         if (rval .ne. rval .or. abs(rval) .gt. huge(rval))
     &        call gen_fail(dk_lineno, item, trim(what)//
     &        ' is not a finite single-precision number')
         dk_vr(j) = rval
      else
         read(val, *, iostat=ios) dval
         if (ios .ne. 0) goto 90
         if (dval .ne. dval .or. abs(dval) .gt. huge(dval))
     &        call gen_fail(dk_lineno, item, trim(what)//
     &        ' is not a finite number')
         dk_vd(j) = dval
      endif
      return

 90   if (type .eq. 'I') then
         call gen_fail(dk_lineno, item, trim(what)//
     &        ' is not an integer')
      else
         call gen_fail(dk_lineno, item, trim(what)//
     &        ' is not a number')
      endif
      end
