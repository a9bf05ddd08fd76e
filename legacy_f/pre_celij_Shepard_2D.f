c     pre_celij_Shepard_2D -- neighbour-cell visit (j1, j2) of the
c     Shepard filter: fluid particles of j1 against fluid particles of
c     j2.  Spec algorithm.md 8, 17.14; pair sums in pair_Shepard_2D.
      subroutine pre_celij_Shepard_2D(j1, j2, lx2)
      include 'common.2D'
      integer j1, j2, lx2
      integer ii, jj, i, j
      real(kind_p) drx, drz
      real rr2

      if (nc(j2, 2) .eq. 0) return
      do ii = 1, nc(j1, 2)
         i = ibox(ii, j1, 2)
         do jj = 1, nc(j2, 2)
            j = ibox(jj, j2, 2)
            drx = xp(i) - xp(j)
            drz = zp(i) - zp(j)
            if (i_periodicOBs(1) .eq. 1)
     &           call periodicityCorrection_2D(i, j, drx, lx2)
            rr2 = drx*drx + drz*drz
            if (rr2 .lt. fourh2 .and. rr2 .gt. 1.e-18)
     &           call pair_Shepard_2D(i, j, drx, drz, rr2)
         enddo
      enddo
      end
