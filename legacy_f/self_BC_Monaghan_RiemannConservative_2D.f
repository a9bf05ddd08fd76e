c     self_BC_Monaghan_RiemannConservative_2D -- the visit loop
c     of self_BC_Monaghan_2D for the conservative Riemann formulation:
c     boundaries: boundary-fluid pairs when kind_p1 = 1 (pass A), fluid
c     pairs (i before j in the list) when kind_p1 = 2 (pass B).  Spec
c     algorithm.md 5.2 item 6, 17.5; no periodic correction in a self
c     visit.  The pair physics is in pair_Monaghan_RiemannConservative_2D.
      subroutine self_BC_Monaghan_RiemannConservative_2D(j1, kind_p1,
     &     ini_kind_p2)
      include 'common.2D'
      integer j1, kind_p1, ini_kind_p2
      integer ii, jj, i, j, jstart
      real(kind_p) drx, drz
      real rr2

      do ii = 1, nc(j1, kind_p1)
         i = ibox(ii, j1, kind_p1)
         if (kind_p1 .eq. 1) then
            jstart = 1
         else
            jstart = ii + 1
         endif
         do jj = jstart, nc(j1, 2)
            j = ibox(jj, j1, 2)
            drx = xp(i) - xp(j)
            drz = zp(i) - zp(j)
            rr2 = drx*drx + drz*drz
            if (rr2 .lt. fourh2 .and. rr2 .gt. 1.e-18)
     &           call pair_Monaghan_RiemannConservative_2D(i, j,
     &                drx, drz, rr2)
         enddo
      enddo
      end
