c     self_BC_Dalrymple_FloatingBodies_2D -- same-cell visit of cell j1
c     with dynamic boundaries in a run with floating bodies: pass A
c     (kind_p1 = 1) first every boundary pair (i, j later than i in
c     the list), then every boundary-fluid pair; pass B (kind_p1 = 2)
c     the fluid pairs (i before j in the list).  No periodic
c     correction in a self visit.  Spec floating-bodies.md 3.1;
c     algorithm.md 5.2 item 6, 17.5; the pair physics is in
c     pair_Dalrymple_FloatingBodies_2D.
      subroutine self_BC_Dalrymple_FloatingBodies_2D(j1, kind_p1,
     &     ini_kind_p2)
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
     &              call pair_Dalrymple_FloatingBodies_2D(i, j, drx,
     &              drz, rr2)
            enddo
         enddo
      enddo
      end
