      subroutine msph_vals(type, nmin, nmax, item, n)
c     ------------------------------------------------------------------
c     Micro-SPH block: the values of one keyword, read from dk_pos on
c     the current line only (docs/microsph.md, "Deck extension"):
c       * separators as in the legacy deck: blanks, tabs, CRs, a comma
c         or a semicolon; two commas/semicolons with no value between
c         them are a null value (refused);
c       * r*c is r copies of c; a '/' ends the values;
c       * nmin to nmax (<= max_dk) values of one type ('I', 'R' or
c         'D', see msph_conv); once nmin are read, a field that is not
c         a number (msph_isnum) ends the values: it and the rest of the
c         line are comment text; once nmax are read, the next field
c         must not be a number (too many values);
c       * dk_pos is left at the first field after the values.
c     Result: n values in dk_vi / dk_vr / dk_vd(1..n), lines
c     dk_ln(1..n).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*1 type
      character*(*) item
      integer nmin, nmax, n
      integer ist, iend, ltok, ip, irep, j, k
      logical sepc
      character*1 c
      character*256 tok

      n = 0
      sepc = .false.
 10   call msph_skipbl
      if (dk_pos .gt. dk_len) goto 80
      c = dk_line(dk_pos:dk_pos)
      if (c .eq. ',' .or. c .eq. ';') then
         dk_pos = dk_pos + 1
         if (n .lt. nmax) then
            if (sepc) call gen_fail(dk_lineno, item, 'value '//
     &           trim(fmt_int(n+1))//' is empty (null value between '//
     &           'separators)')
            sepc = .true.
         endif
         goto 10
      endif
      if (c .eq. '/') then
         dk_pos = dk_len + 1
         goto 80
      endif

c     a field: everything up to the next separator
      ist = dk_pos
 20   if (dk_pos .le. dk_len) then
         c = dk_line(dk_pos:dk_pos)
         if (.not. (c .eq. ' ' .or. c .eq. char(9) .or. c .eq. char(13)
     &        .or. c .eq. ',' .or. c .eq. ';' .or. c .eq. '/')) then
            dk_pos = dk_pos + 1
            goto 20
         endif
      endif
      iend = dk_pos - 1
      ltok = iend - ist + 1
      if (n .ge. nmin) then
         if (.not. msph_isnum(dk_line(ist:iend))) then
c           comment text (or the next word) starts here
            dk_pos = ist
            goto 80
         endif
         if (n .ge. nmax) then
            if (ltok .gt. 40) ltok = 40
            call gen_fail(dk_lineno, item, 'takes '//
     &           trim(fmt_int(nmax))//' value(s), found more: '''//
     &           dk_line(ist:ist+ltok-1)//''' (comment text after '//
     &           'the values must not start with a number)')
         endif
      endif
      if (ltok .gt. len(tok)) then
         call msph_conv(type, dk_line(ist:iend), n+1, item)
      endif
      tok = dk_line(ist:iend)

c     repeat count r*c
      irep = 1
      ip = index(tok(1:ltok), '*')
      if (ip .gt. 0) then
         if (ip .eq. 1 .or. ip .gt. 10) goto 90
         do j = 1, ip-1
            if (llt(tok(j:j),'0') .or. lgt(tok(j:j),'9')) goto 90
         end do
         read(tok(1:ip-1),*) irep
         if (irep .eq. 0) call gen_fail(dk_lineno, item,
     &        'zero repeat count in '''//tok(1:ltok)//'''')
         if (ip .eq. ltok) call gen_fail(dk_lineno, item,
     &        'value '//trim(fmt_int(n+1))//' is empty (null value '''//
     &        tok(1:ltok)//''')')
         if (index(tok(ip+1:ltok), '*') .gt. 0) goto 90
         if (n + irep .gt. nmax) call gen_fail(dk_lineno, item,
     &        'the repeat count in '''//tok(1:ltok)//''' gives more '//
     &        'than '//trim(fmt_int(nmax))//' value(s)')
         call msph_conv(type, tok(ip+1:ltok), n+1, item)
      else
         call msph_conv(type, tok(1:ltok), n+1, item)
      endif
      do k = 2, irep
         dk_vi(n+k) = dk_vi(n+1)
         dk_vr(n+k) = dk_vr(n+1)
         if (type .eq. 'D') dk_vd(n+k) = dk_vd(n+1)
         dk_ln(n+k) = dk_ln(n+1)
      end do
      n = n + irep
      sepc = .false.
      goto 10

 80   if (n .lt. nmin) then
         if (nmin .eq. nmax) then
            call gen_fail(dk_lineno, item, 'expects '//
     &           trim(fmt_int(nmin))//' value(s) on its line, found '//
     &           trim(fmt_int(n)))
         else
            call gen_fail(dk_lineno, item, 'expects '//
     &           trim(fmt_int(nmin))//' to '//trim(fmt_int(nmax))//
     &           ' values on its line, found '//trim(fmt_int(n)))
         endif
      endif
      return

 90   call msph_conv(type, tok(1:ltok), n+1, item)
      end
