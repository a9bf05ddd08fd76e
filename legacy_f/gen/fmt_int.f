      character*24 function fmt_int(ival)
c     ------------------------------------------------------------------
c     Integer -> left-adjusted text (for messages only).
c     ------------------------------------------------------------------
      implicit none
      integer ival
      character*24 buf

      write(buf,'(I24)') ival
      fmt_int = adjustl(buf)
      end
