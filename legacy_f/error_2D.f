c     error_2D -- reports bad input and stops the solver with exit
c     status 1: "SPHYSICS_2D: <file> line <n>: <item>: <message>" on
c     standard error (the line part is left out when nline <= 0, the
c     item when it is the file itself).
c     Output files already written are closed intact by the stop.
      subroutine error_2D(fname, nline, item, msg)
      implicit none
      character*(*) fname, item, msg
      integer nline
      character*12 cnum

      if (nline .gt. 0) then
         write(cnum, '(i0)') nline
         write(0, '(a)') 'SPHYSICS_2D: '//trim(fname)//' line '//
     &        trim(cnum)//': '//trim(item)//': '//trim(msg)
      else if (item .eq. fname) then
         write(0, '(a)') 'SPHYSICS_2D: '//trim(fname)//': '//trim(msg)
      else
         write(0, '(a)') 'SPHYSICS_2D: '//trim(fname)//': '//
     &        trim(item)//': '//trim(msg)
      endif
      call exit(1)
      end
