c     indat_bad_2D -- stops on an unusable integer INDAT value:
c     "INDAT line <n>: <item>: <value>: <why>".
      subroutine indat_bad_2D(nline, item, ival, why)
      implicit none
      integer nline, ival
      character*(*) item, why
      character*16 cval

      write(cval, '(i0)') ival
      call error_2D('INDAT', nline, item, trim(cval)//': '//why)
      end
