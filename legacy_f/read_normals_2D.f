c     read_normals_2D -- repulsive boundaries: reads NORMALS.init, one
c     line per boundary particle (normal, index, rank, previous and
c     next neighbour, position), keeping only the neighbour links; the
c     normals are recomputed by updateNormals_2D.  A link to a fluid
c     particle (nb+1..np: the generator's Monaghan wedge top face,
c     particle-generation.md 4) is kept, as the legacy does, with a
c     note: line.
c     Spec file-formats.md 2.3, algorithm.md 2 item 7.
      subroutine read_normals_2D
      include 'common.2D'
      integer i, ios, idx, irank, iprv, inxt, nfl, ifl
      real xn, zn, xx, zz
      character*256 line

      open(14, file = 'NORMALS.init', status = 'old', iostat = ios)
      if (ios .ne. 0) call error_2D('NORMALS.init', 0, 'NORMALS.init',
     &     'cannot open the file, needed with repulsive boundaries'//
     &     ' (INDAT line 5, IBC = 1)')
      nfl = 0
      ifl = 0
      do i = 1, nb
         read(14, '(a)', iostat = ios) line
         if (ios .ne. 0) call error_2D('NORMALS.init', i,
     &        'boundary particle', 'missing: the file ends before'//
     &        ' the nb boundary particles of INDAT line 27')
         read(line, *, iostat = ios) xn, zn, idx, irank, iprv, inxt,
     &        xx, zz
         if (ios .ne. 0) call error_2D('NORMALS.init', i,
     &        'nx, nz, i, rank, previous, next, x, z',
     &        'not readable: "'//trim(line)//'"')
         if (idx .ne. i) call error_2D('NORMALS.init', i, 'index',
     &        'does not match the line number')
         if (iprv .lt. 1 .or. iprv .gt. np .or. inxt .lt. 1 .or.
     &       inxt .gt. np) call error_2D('NORMALS.init', i,
     &        'previous/next neighbour', 'must lie in 1..np')
         if (iprv .gt. nb .or. inxt .gt. nb) then
            nfl = nfl + 1
            if (ifl .eq. 0) ifl = i
         endif
         iBP_prev(i) = iprv
         iBP_next(i) = inxt
      enddo
      close(14)
      if (nfl .gt. 0) write(6, '(a, i0, a, i0, a)')
     &     'note: NORMALS.init: ', nfl, ' boundary particle(s)'//
     &     ' (the first: ', ifl, ') link to a fluid particle,'//
     &     ' whose position then enters their normal (the Monaghan'//
     &     ' wedge''s top-face links, particle-generation.md 4)'
      end
