c     pre_self_Shepard_2D -- same-cell visit of cell j1 of the Shepard
c     filter: fluid pairs, i before j in the list.  Spec algorithm.md
c     8, 17.14; pair sums in pair_Shepard_2D.
      subroutine pre_self_Shepard_2D(j1)
      include 'common.2D'
      integer j1
      integer ii, jj, i, j
      real(kind_p) drx, drz
      real rr2

      do ii = 1, nc(j1, 2)
         i = ibox(ii, j1, 2)
         do jj = ii + 1, nc(j1, 2)
            j = ibox(jj, j1, 2)
            drx = xp(i) - xp(j)
            drz = zp(i) - zp(j)
            rr2 = drx*drx + drz*drz
            if (rr2 .lt. fourh2 .and. rr2 .gt. 1.e-18)
     &           call pair_Shepard_2D(i, j, drx, drz, rr2)
         enddo
      enddo
      end
