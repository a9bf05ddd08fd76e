      subroutine deck_word(word, item)
c     ------------------------------------------------------------------
c     A character answer (the paddle motion file name, spec deck-
c     format.md 1): the first blank-delimited token of the next deck
c     line.  An empty line is refused (the legacy read would go on with
c     the next line and shift the deck).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*(*) word, item
      integer ist
      character*1 c

      call deck_nextline(item)
 10   if (dk_pos .le. dk_len) then
         c = dk_line(dk_pos:dk_pos)
         if (c .eq. ' ' .or. c .eq. char(9) .or. c .eq. char(13)) then
            dk_pos = dk_pos + 1
            goto 10
         endif
      endif
      if (dk_pos .gt. dk_len) call gen_fail(dk_lineno, item,
     &     'the line is empty (a file name is expected)')
      ist = dk_pos
 20   if (dk_pos .le. dk_len) then
         c = dk_line(dk_pos:dk_pos)
         if (c .ne. ' ' .and. c .ne. char(9) .and. c .ne. char(13)
     &        .and. c .ne. ',') then
            dk_pos = dk_pos + 1
            goto 20
         endif
      endif
      if (dk_pos - ist .gt. len(word)) call gen_fail(dk_lineno, item,
     &     'the file name is longer than '//
     &     trim(fmt_int(len(word)))//' characters')
      word = dk_line(ist:dk_pos-1)
      end
