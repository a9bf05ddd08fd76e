      subroutine write_IPART
c     ------------------------------------------------------------------
c     IPART: one line per particle, 7E16.8: x, z (double), u, w, rho,
c     p, m (single) (file-formats.md 2.2).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer iu, i

      iu = 22
      call open_out(iu, 'IPART')
      do i = 1, np
         write(iu,'(7E16.8)') xp(i), zp(i), up(i), wp(i), rhop(i),
     &        pp(i), pm(i)
      end do
      close(iu)
      end
