c     msph_self_2D -- the same-cell loop of the Micro-SPH passes
c     (color_cal_selfij, norm_cal_selfij, div_cal_selfij,
c     coh_cal_selfij): boundary-fluid pairs of cell j1 when kind_p1 = 1,
c     fluid pairs (j after i in the list) when kind_p1 = 2, then
c     msph_pair_2D(iwhat, ...).  Spec microsph.md 2, 3.
      subroutine msph_self_2D(iwhat, j1, kind_p1)
      include 'common.2D'
      integer iwhat, j1, kind_p1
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
     &           call msph_pair_2D(iwhat, i, j, drx, drz, rr2)
         enddo
      enddo
      end
