c     msph_celij_2D -- the neighbour-cell loop of the Micro-SPH passes
c     (color_cal_celij, norm_cal_celij, div_cal_celij, coh_cal_celij):
c     every particle of kind kind_p1 in cell j1 against every particle
c     of kinds ini_kind_p2..2 in cell j2, the distance test of spec
c     algorithm.md 17.5 steps 1-2 with the periodic correction, then
c     msph_pair_2D(iwhat, ...).  Spec microsph.md 2, 3.
      subroutine msph_celij_2D(iwhat, j1, j2, kind_p1, ini_kind_p2,
     &     lx2)
      include 'common.2D'
      integer iwhat, j1, j2, kind_p1, ini_kind_p2, lx2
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
     &                 call msph_pair_2D(iwhat, i, j, drx, drz, rr2)
               enddo
            enddo
         endif
      enddo
      end
