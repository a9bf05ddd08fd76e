c     indat_bad_real_2D -- stops on an unusable real INDAT value
c     (see indat_bad_2D).
      subroutine indat_bad_real_2D(nline, item, rval, why)
      implicit none
      integer nline
      real rval
      character*(*) item, why
      character*20 cval

      write(cval, '(g14.7)') rval
      call error_2D('INDAT', nline, item,
     &     trim(adjustl(cval))//': '//why)
      end
