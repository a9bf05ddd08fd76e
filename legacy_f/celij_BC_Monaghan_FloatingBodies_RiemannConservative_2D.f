c     celij_BC_Monaghan_FloatingBodies_RiemannConservative_2D -- the visit
c     loop of celij_BC_Monaghan_FloatingBodies_2D for the conservative
c     Riemann formulation (spec floating-bodies.md 3.1, 3.4); the pair
c     physics is in pair_Monaghan_FloatingBodies_RiemannConservative_2D.
      subroutine
     &     celij_BC_Monaghan_FloatingBodies_RiemannConservative_2D(
     &     j1, j2, kind_p1, ini_kind_p2, lx2)
      include 'common.2D'
      integer j1, j2, kind_p1, ini_kind_p2, lx2
      integer kind_p2, kfirst, ii, jj, i, j
      real(kind_p) drx, drz
      real rr2

      kfirst = ini_kind_p2
      if (kind_p1 .eq. 1) kfirst = 1
      do kind_p2 = kfirst, 2
         if (nc(j2, kind_p2) .gt. 0) then
            do ii = 1, nc(j1, kind_p1)
               i = ibox(ii, j1, kind_p1)
               do jj = 1, nc(j2, kind_p2)
                  j = ibox(jj, j2, kind_p2)
                  drx = xp(i) - xp(j)
                  drz = zp(i) - zp(j)
                  if (i_periodicOBs(1) .eq. 1)
     &                 call periodicityCorrection_2D(i, j, drx, lx2)
                  rr2 = drx*drx + drz*drz
                  if (rr2 .lt. fourh2 .and. rr2 .gt. 1.e-18)
     &                 call
     &     pair_Monaghan_FloatingBodies_RiemannConservative_2D(
     &     i, j, drx, drz, rr2)
               enddo
            enddo
         endif
      enddo
      end
