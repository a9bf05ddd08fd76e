      character*24 function fmt_real(rval)
c     ------------------------------------------------------------------
c     Real (single) -> left-adjusted text (for messages only).
c     ------------------------------------------------------------------
      implicit none
      real rval
      character*24 buf

      write(buf,'(G15.7)') rval
      fmt_real = adjustl(buf)
      end
