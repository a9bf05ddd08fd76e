c     celij_BC_Monaghan_RiemannNonConservative_2D -- the visit loop
c     of celij_BC_Monaghan_2D for the non-conservative Riemann formulation:
c     force evaluation with repulsive (Monaghan) boundaries: every
c     particle of kind kind_p1 in cell j1 against every particle of
c     kinds ini_kind_p2..2 in cell j2, in list order.  lx2 = column of
c     j1 plus one, the flag of the periodic separation correction.
c     Spec algorithm.md 5.2 items 5-6, 12, 17.5 steps 1-2; the pair
c     physics is in pair_Monaghan_RiemannNonConservative_2D.
      subroutine celij_BC_Monaghan_RiemannNonConservative_2D(j1,
     &     j2, kind_p1, ini_kind_p2, lx2)
      include 'common.2D'
      integer j1, j2, kind_p1, ini_kind_p2, lx2
      integer kind_p2, ii, jj, i, j
      real(kind_p) drx, drz
      real rr2

      do kind_p2 = ini_kind_p2, 2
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
     &                 call pair_Monaghan_RiemannNonConservative_2D(
     &                 i, j, drx, drz, rr2)
               enddo
            enddo
         endif
      enddo
      end
