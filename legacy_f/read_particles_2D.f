c     read_particles_2D -- reads np particles from IPART (ifile = 0)
c     or PART_<ifile> in the fixed 7E16.8 layout (x, z, u, w, rho, p,
c     m; the pressure is recomputed later from rho).  Every field must
c     be present and a number; rho and m must be positive.
c     Spec file-formats.md 2.2, 3.1.
      subroutine read_particles_2D(ifile)
      include 'common.2D'
      integer ifile
      character*40 fname
      character*512 line
      character*16 field
      character*4 names(7)
      integer i, k, ios
      real vals(7)
      real(kind_p) xr, zr
      data names /'x', 'z', 'u', 'w', 'rho', 'p', 'm'/

      if (ifile .eq. 0) then
         fname = 'IPART'
      else
         write(fname, '(a,i4.4)') 'PART_', ifile
      endif
      write(6, *) 'Reading the particles from ', trim(fname)

      open(13, file = fname, status = 'old', iostat = ios)
      if (ios .ne. 0) call error_2D(trim(fname), 0, 'particles',
     &     'cannot open the file')
      do i = 1, np
         read(13, '(a)', iostat = ios) line
         if (ios .ne. 0) call error_2D(trim(fname), i, 'particle',
     &        'missing: the file ends before the np particles'//
     &        ' that INDAT line 26 announces')
         do k = 1, 7
            field = line(16*(k - 1) + 1:16*k)
            if (field .eq. ' ') call error_2D(trim(fname), i,
     &           'field '//char(48 + k)//' ('//trim(names(k))//')',
     &           'blank (each of the 7 fields has 16 columns)')
            read(field, '(e16.8)', iostat = ios) vals(k)
            if (ios .ne. 0 .or. vals(k) .ne. vals(k))
     &           call error_2D(trim(fname), i,
     &           'field '//char(48 + k)//' ('//trim(names(k))//')',
     &           'not a number: "'//field//'"')
         enddo
         read(line, '(2e16.8)') xr, zr
         xp(i) = xr
         zp(i) = zr
         up(i) = vals(3)
         wp(i) = vals(4)
         rhop(i) = vals(5)
         p(i) = vals(6)
         pm(i) = vals(7)
         if (.not. (rhop(i) .gt. 0.)) call error_2D(trim(fname), i,
     &        'field 5 (rho)', 'density must be positive')
         if (.not. (pm(i) .gt. 0.)) call error_2D(trim(fname), i,
     &        'field 7 (m)', 'mass must be positive')
      enddo
      close(13)
      end
