c     read_int_2D -- reads one integer, list-directed, from the next
c     non-blank line of unit iu (file fname, nline lines read so far);
c     text after the value is ignored.  A missing line or a value that
c     is not an integer stops with a message naming the file, line and
c     item (error_2D).
      subroutine read_int_2D(iu, fname, nline, item, ival)
      implicit none
      integer iu, nline, ival
      character*(*) fname, item
      character*256 line
      integer ios

   10 read(iu, '(a)', iostat = ios) line
      if (ios .ne. 0) call error_2D(fname, nline + 1, item,
     &     'missing (the file ends here)')
      nline = nline + 1
      if (len_trim(line) .eq. 0) goto 10
      read(line, *, iostat = ios) ival
      if (ios .ne. 0) call error_2D(fname, nline, item,
     &     'not an integer: "'//trim(line)//'"')
      end
