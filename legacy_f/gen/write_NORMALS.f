      subroutine write_NORMALS
c     ------------------------------------------------------------------
c     NORMALS.init (Monaghan BC only, file-formats.md 2.3): per
c     boundary particle the normal, own index, 0, previous and next
c     neighbour, and the position rounded to single; every field is
c     followed by one blank.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer iu, i

      iu = 23
      call open_out(iu, 'NORMALS.init')
      do i = 1, nb
         write(iu,100) xnb(i), znb(i), i, 0, iprev(i), inext(i),
     &        real(xp(i), 4), real(zp(i), 4)
      end do
      close(iu)
 100  format(2(E16.8,' '),4(I6,' '),4(E16.8,' '))
      end
