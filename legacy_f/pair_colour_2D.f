c     pair_colour_2D -- colour sums of one fluid pair: c_i += V_j W when
c     j is in the coloured phase, c_j += V_i W when i is (the smoothed
c     colour of thesis Eq. 16 as spec microsph.md 2 item 1 reads it).
      subroutine pair_colour_2D(i, j, drx, drz, rr2)
      include 'common.2D'
      integer i, j
      real(kind_p) drx, drz
      real rr2
      real frx, frz, Wab

      call kernel_2D(drx, drz, rr2, frx, frz, Wab)
      if (iphase(j) .eq. icolour_phase)
     &     colour(i) = colour(i) + pVol(j)*Wab
      if (iphase(i) .eq. icolour_phase)
     &     colour(j) = colour(j) + pVol(i)*Wab
      end
