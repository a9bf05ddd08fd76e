c     celij_BC_Monaghan_FloatingBodies_2D -- neighbour-cell visit
c     (j1, j2) of the force evaluation with repulsive boundaries in a run
c     with floating bodies: every particle of kind kind_p1 in cell j1
c     against every particle of the partner kinds in cell j2, in list
c     order; the partner kinds are boundary then fluid in pass A
c     (kind_p1 = 1), ini_kind_p2..2 in pass B.  lx2 = column of j1
c     plus one, the flag of the periodic separation correction.
c     Spec floating-bodies.md 3.1; algorithm.md 5.2 items 5-6, 12,
c     17.5 steps 1-2; the pair physics is in
c     pair_Monaghan_FloatingBodies_2D.
      subroutine celij_BC_Monaghan_FloatingBodies_2D(j1, j2, kind_p1,
     &     ini_kind_p2, lx2)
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
     &                 call pair_Monaghan_FloatingBodies_2D(i, j,
     &                 drx, drz, rr2, 0)
               enddo
            enddo
         endif
      enddo
      end
