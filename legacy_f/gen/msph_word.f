      subroutine msph_word(ist, iend)
c     ------------------------------------------------------------------
c     Micro-SPH block: the next word of the current line (a keyword,
c     the kind of a region, END and MICRO-SPH).  Blanks, tabs, CRs,
c     commas and semicolons before it are skipped; the word runs up to
c     the next separator (blank, tab, CR, comma, semicolon, '/').  A
c     '/' is a word of its own.  Result: dk_line(ist:iend), empty
c     (iend = ist - 1) at the end of the line; dk_pos is moved past it.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer ist, iend
      character*1 c

 10   if (dk_pos .le. dk_len) then
         c = dk_line(dk_pos:dk_pos)
         if (c .eq. ' ' .or. c .eq. char(9) .or. c .eq. char(13) .or.
     &        c .eq. ',' .or. c .eq. ';') then
            dk_pos = dk_pos + 1
            goto 10
         endif
      endif
      ist = dk_pos
      if (dk_pos .le. dk_len) then
         if (dk_line(dk_pos:dk_pos) .eq. '/') then
            dk_pos = dk_pos + 1
            iend = ist
            return
         endif
      endif
 20   if (dk_pos .le. dk_len) then
         c = dk_line(dk_pos:dk_pos)
         if (.not. (c .eq. ' ' .or. c .eq. char(9) .or. c .eq. char(13)
     &        .or. c .eq. ',' .or. c .eq. ';' .or. c .eq. '/')) then
            dk_pos = dk_pos + 1
            goto 20
         endif
      endif
      iend = dk_pos - 1
      end
