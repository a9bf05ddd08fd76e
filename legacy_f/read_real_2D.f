c     read_real_2D -- reads one REAL*4, list-directed, from the next
c     non-blank line of unit iu; see read_int_2D.
      subroutine read_real_2D(iu, fname, nline, item, rval)
      implicit none
      integer iu, nline
      real rval
      character*(*) fname, item
      character*256 line
      integer ios

   10 read(iu, '(a)', iostat = ios) line
      if (ios .ne. 0) call error_2D(fname, nline + 1, item,
     &     'missing (the file ends here)')
      nline = nline + 1
      if (len_trim(line) .eq. 0) goto 10
      read(line, *, iostat = ios) rval
      if (ios .ne. 0) call error_2D(fname, nline, item,
     &     'not a number: "'//trim(line)//'"')
      if (rval .ne. rval .or. abs(rval) .gt. huge(rval))
     &     call error_2D(fname, nline, item,
     &     'not a finite number: "'//trim(line)//'"')
      end
