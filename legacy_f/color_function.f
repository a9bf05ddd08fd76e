c     color_function -- the colour of every fluid particle (thesis
c     Eq. 16; spec microsph.md 2 item 1): c_a = V_a chi_a W(0) +
c     sum_b V_b chi_b W_ab over fluid neighbours, chi = 1 in the
c     coloured phase; the self term is added after the pair pass.
c     Boundary particles have c = 0.
      subroutine color_function
      include 'common.2D'
      integer i

      do i = 1, np
         colour(i) = 0.
      enddo
      call cell_pairs_2D(5)
      do i = nb + 1, np
         if (iphase(i) .eq. icolour_phase)
     &        colour(i) = colour(i) + pVol(i)*adh
      enddo
      end
