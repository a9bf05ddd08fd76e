      subroutine deck_read(types, item)
c     ------------------------------------------------------------------
c     One answer of the deck = one list-directed READ of the legacy
c     generator (spec deck-format.md 1), done on the text of the deck
c     so that every error can name its line:
c       * the read starts on a new line and takes len(types) values;
c         types(j:j) = 'I' integer, 'R' REAL*4, 'D' REAL*8 target;
c       * values are separated by blanks, tabs, commas or semicolons
c         (a CR counts as a blank, so CRLF decks work; a record ends
c         at a line feed only, see deck_nextline);
c       * once all values are read the rest of the line is ignored;
c       * a line with fewer values and nothing else continues on the
c         next line; further text on it is taken as the next value and
c         is then a bad-value error (as in the legacy);
c       * r*c gives r copies of c (all of one type, as in gfortran);
c       * a null value (empty field, r*) or a '/' before the last value
c         would leave the target undefined in the legacy: refused.
c     Null values follow gfortran 12 exactly (checked against its own
c     list-directed READ): a comma or semicolon at the start of the
c     read or after another comma/semicolon is a null value, except
c     that after a line end not preceded by a comma one comma (not a
c     semicolon) belongs to that line end (and so on over further line
c     ends: blank line, comma, line end, comma, ...).  A '/' that is the first
c     character after a line end still lets the value written right
c     after it be read (then the read ends), as gfortran 12 does.
c     Results: dk_vi / dk_vr / dk_vd(j), line of each value dk_ln(j).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*(*) types, item
      integer nval, nitem, ist, iend, irep, k, ip, ltok, j, istate
      integer ist_s, ist_v, ist_c, ist_e, ist_x
      parameter (ist_s = 0, ist_v = 1, ist_c = 2, ist_e = 3)
      parameter (ist_x = 4)
      logical issep, isnull, aeol, slashed
      character*1 c
      character*256 tok, val

      nval = len(types)
      nitem = 0
c     state: start of the read / after a value / after a comma /
c     after a line end that followed the start, a value or an absorbed
c     comma / after a comma absorbed by such a line end
      istate = ist_s
      aeol = .false.
      slashed = .false.
      call deck_nextline(item)

 10   continue
c     skip blanks, tabs and carriage returns
 20   if (dk_pos .le. dk_len) then
         c = dk_line(dk_pos:dk_pos)
         if (c .eq. ' ' .or. c .eq. char(9) .or. c .eq. char(13)) then
            dk_pos = dk_pos + 1
            goto 20
         endif
      endif
      if (dk_pos .gt. dk_len) then
         if (dk_trunc) call gen_fail(dk_lineno, item,
     &        'line longer than '//trim(fmt_int(len_dk))//
     &        ' characters and the answer is not complete')
c        end of the line: the read goes on with the next line
         if (istate .ne. ist_c) istate = ist_e
         aeol = .true.
         call deck_nextline(item)
         goto 10
      endif

      c = dk_line(dk_pos:dk_pos)
      if (c .eq. ',' .or. c .eq. ';') then
         dk_pos = dk_pos + 1
         if (c .eq. ',' .and. istate .eq. ist_e) then
            istate = ist_x
            aeol = .false.
            goto 10
         endif
         isnull = istate .ne. ist_v
         if (isnull) call gen_fail(dk_lineno, item,
     &        'value '//trim(fmt_int(nitem+1))//' of '//
     &        trim(fmt_int(nval))//' is empty (null value between '//
     &        'separators); the legacy would leave it undefined')
         istate = ist_c
         aeol = .false.
         goto 10
      endif
      if (c .eq. '/' .and. aeol) then
c        gfortran quirk: the value right after the '/' is still read
         slashed = .true.
         dk_pos = dk_pos + 1
         issep = dk_pos .gt. dk_len
         if (.not. issep) then
            c = dk_line(dk_pos:dk_pos)
            issep = c .eq. ' ' .or. c .eq. char(9) .or. c .eq. char(13)
     &           .or. c .eq. ',' .or. c .eq. ';' .or. c .eq. '/'
         endif
         if (.not. issep) goto 25
      endif
      if (c .eq. '/' .or. slashed) then
         call gen_fail(dk_lineno, item,
     &        '''/'' ends the answer after '//trim(fmt_int(nitem))//
     &        ' of '//trim(fmt_int(nval))//' values; the legacy '//
     &        'would leave the rest undefined')
      endif

c     a value: everything up to the next separator
 25   ist = dk_pos
 30   if (dk_pos .le. dk_len) then
         c = dk_line(dk_pos:dk_pos)
         issep = c .eq. ' ' .or. c .eq. char(9) .or. c .eq. char(13)
     &        .or. c .eq. ',' .or. c .eq. ';' .or. c .eq. '/'
         if (.not. issep) then
            dk_pos = dk_pos + 1
            goto 30
         endif
      endif
      iend = dk_pos - 1
      istate = ist_v
      aeol = .false.
      ltok = iend - ist + 1
      if (ltok .gt. len(tok)) then
         call gen_fail(dk_lineno, item, 'value '//
     &        trim(fmt_int(nitem+1))//' of '//trim(fmt_int(nval))//
     &        ' ('''//dk_line(ist:ist+39)//'...'') is not a number')
      endif
      tok = dk_line(ist:iend)

c     repeat count r*c
      irep = 1
      val = tok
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
     &        'value '//trim(fmt_int(nitem+1))//' of '//
     &        trim(fmt_int(nval))//' is empty (null value '''//
     &        tok(1:ltok)//'''); the legacy would leave it undefined')
         val = tok(ip+1:ltok)
         if (index(val, '*') .gt. 0) goto 90
      endif

      do k = 1, irep
         if (nitem .lt. nval) then
            nitem = nitem + 1
c           gfortran refuses a repeated value for targets of another
c           type or kind than the first one
            if (k .gt. 1 .and. types(nitem:nitem) .ne.
     &           types(nitem-1:nitem-1)) call gen_fail(dk_lineno,
     &           item, 'the repeat count in '''//tok(1:ltok)//
     &           ''' covers values of different types (integer/real)')
            call deck_conv(types(nitem:nitem), val, nitem, nval, item)
         endif
      end do
      if (slashed .and. nitem .lt. nval) call gen_fail(dk_lineno,
     &     item, '''/'' ends the answer after '//
     &     trim(fmt_int(nitem))//' of '//trim(fmt_int(nval))//
     &     ' values; the legacy would leave the rest undefined')
      if (nitem .lt. nval) goto 10
      return

 90   call deck_conv(types(nitem+1:nitem+1), tok, nitem+1, nval, item)
c     (deck_conv does not return for such a token)
      call gen_fail(dk_lineno, item, 'bad repeat count in '''//
     &     tok(1:ltok)//'''')
      end
