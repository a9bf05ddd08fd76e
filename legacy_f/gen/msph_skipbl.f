      subroutine msph_skipbl
c     ------------------------------------------------------------------
c     Micro-SPH block: moves dk_pos over blanks, tabs and carriage
c     returns of the current line.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*1 c

 10   if (dk_pos .le. dk_len) then
         c = dk_line(dk_pos:dk_pos)
         if (c .eq. ' ' .or. c .eq. char(9) .or. c .eq. char(13)) then
            dk_pos = dk_pos + 1
            goto 10
         endif
      endif
      end
