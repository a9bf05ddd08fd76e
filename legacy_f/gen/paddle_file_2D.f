      subroutine paddle_file_2D(fname, iline, xstart)
c     ------------------------------------------------------------------
c     Prescribed paddle motion (spec deck-format.md 4.3, moving-
c     boundaries.md 2): the generator opens the motion file and takes
c     the x of its first record "t x u" (single) as the paddle start.
c     A missing or unreadable file is refused, naming the deck line.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*(*) fname
      integer iline, ios
      real xstart, t1, u1
      logical there

      inquire(file=trim(fname), exist=there)
      if (.not. there) call gen_fail(iline, 'paddle motion file name',
     &     'the file '''//trim(fname)//''' does not exist in the '//
     &     'run folder')
      open(67, file=trim(fname), status='old', iostat=ios)
      if (ios .ne. 0) call gen_fail(iline, 'paddle motion file name',
     &     'the file '''//trim(fname)//''' cannot be opened')
      read(67, *, iostat=ios) t1, xstart, u1
      close(67)
      if (ios .ne. 0) call gen_fail(iline, 'paddle motion file name',
     &     'the first record of '''//trim(fname)//''' is not '//
     &     '"t x u"')
      write(6,*) ' paddle start position from the motion file: ',
     &     xstart
      end
