c     read_wedge_2D -- the Raichlen sliding wedge: tan(slope) from
c     Tsunami_Landslide.txt line 2, and the motion table of
c     Benchmark_4_run30.txt in the run folder (line 1 the number of
c     samples n <= 1000, then n lines t, d with d in cm, kept in m).
c     A missing motion file is refused naming it (the legacy creates
c     an empty file and stops with an end-of-file error); the file is
c     not created.  Prints the note: line of the wedge's legacy
c     behaviour.  Spec floating-bodies.md 9, 10 item 9;
c     file-formats.md 2.6.
      subroutine read_wedge_2D
      include 'common.2D'
      character*256 line
      character*24 fname
      integer nl, ios, iflg, k
      real tr, dr

      nl = 0
      open(15, file = 'Tsunami_Landslide.txt', status = 'old',
     &     iostat = ios)
      if (ios .ne. 0) call error_2D('Tsunami_Landslide.txt', 0,
     &     'Tsunami_Landslide.txt', 'cannot open the file')
      call read_int_2D(15, 'Tsunami_Landslide.txt', nl, 'wedge flag',
     &     iflg)
      call read_real_2D(15, 'Tsunami_Landslide.txt', nl, 'tan(slope)',
     &     tan_slope)
      close(15)

      fname = 'Benchmark_4_run30.txt'
      open(16, file = fname, status = 'old', iostat = ios)
      if (ios .ne. 0) call error_2D(fname, 0, fname,
     &     'cannot open the wedge motion table, which the sliding'//
     &     ' wedge (Tsunami_Landslide.txt line 1 = 1) needs in the'//
     &     ' run folder under this name (floating-bodies.md 9)')
      nl = 0
      call read_int_2D(16, fname, nl, 'number of samples', n_wedge)
      if (n_wedge .lt. 1 .or. n_wedge .gt. nwedge_max)
     &     call error_2D(fname, nl, 'number of samples',
     &     'must lie in 1..1000 (the legacy limit)')
      do k = 1, n_wedge
   10    read(16, '(a)', iostat = ios) line
         if (ios .ne. 0) call error_2D(fname, nl + 1, 't d',
     &        'missing: the file ends before the samples of line 1')
         nl = nl + 1
         if (len_trim(line) .eq. 0) goto 10
         read(line, *, iostat = ios) tr, dr
         if (ios .ne. 0) call error_2D(fname, nl, 't d',
     &        'not two numbers: "'//trim(line)//'"')
         t_wedge(k) = tr
         d_wedge(k) = dr*0.01
      enddo
      close(16)
      write(6, '(a)') 'note: sliding wedge: it keeps its last'//
     &     ' velocities after the motion table ends, and needs'//
     &     ' Benchmark_4_run30.txt in the run folder'//
     &     ' (floating-bodies.md 9, 10 item 9)'
      end
