c     self_BC_Monaghan_FloatingBodies_RiemannConservative_2D -- the visit
c     loop of self_BC_Monaghan_FloatingBodies_2D for the conservative
c     Riemann formulation (spec floating-bodies.md 3.1, 3.4); the pair
c     physics is in pair_Monaghan_FloatingBodies_RiemannConservative_2D.
      subroutine
     &     self_BC_Monaghan_FloatingBodies_RiemannConservative_2D(
     &     j1, kind_p1, ini_kind_p2)
      include 'common.2D'
      integer j1, kind_p1, ini_kind_p2
      integer kind_p2, kfirst, ii, jj, i, j, jstart
      real(kind_p) drx, drz
      real rr2

      kfirst = 2
      if (kind_p1 .eq. 1) kfirst = 1
      do kind_p2 = kfirst, 2
         do ii = 1, nc(j1, kind_p1)
            i = ibox(ii, j1, kind_p1)
            if (kind_p1 .eq. kind_p2) then
               jstart = ii + 1
            else
               jstart = 1
            endif
            do jj = jstart, nc(j1, kind_p2)
               j = ibox(jj, j1, kind_p2)
               drx = xp(i) - xp(j)
               drz = zp(i) - zp(j)
               rr2 = drx*drx + drz*drz
               if (rr2 .lt. fourh2 .and. rr2 .gt. 1.e-18)
     &              call
     &     pair_Monaghan_FloatingBodies_RiemannConservative_2D(
     &     i, j, drx, drz, rr2)
            enddo
         enddo
      enddo
      end
