      subroutine msph_conv(type, tok, j, item)
c     ------------------------------------------------------------------
c     Micro-SPH block: value j of a keyword, the field tok (without
c     separators and repeat count), converted as the deck's answers
c     are (deck_conv, gfortran's list-directed READ): type 'I' integer
c     (no decimal point or exponent), 'R' REAL*4, 'D' REAL*8; non-finite
c     reals and fields with '*' or longer than 256 characters are
c     refused.  Result in dk_vi(j), dk_vr(j) or dk_vd(j), its line in
c     dk_ln(j).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*1 type
      character*(*) tok, item
      integer j
      character*16 what

      if (len(tok) .gt. 256) then
         what = 'a number'
         if (type .eq. 'I') what = 'an integer'
         dk_ln(j) = dk_lineno
         call gen_fail(dk_lineno, item, 'value '//trim(fmt_int(j))//
     &        ' ('''//tok(1:40)//''') is not '//trim(what))
      endif
      call deck_conv(type, tok, j, 0, item)
      end
