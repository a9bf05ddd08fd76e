c     msph_pair_2D -- one pair of a Micro-SPH pass, by pass: 5 colour,
c     6 normal, 7 curvature, 8 adhesion and cohesion, 10 the Adami
c     wall sums (the iwhat of
c     cell_pairs_2D).  Spec microsph.md 2, 3.
      subroutine msph_pair_2D(iwhat, i, j, drx, drz, rr2)
      include 'common.2D'
      integer iwhat, i, j
      real(kind_p) drx, drz
      real rr2

      if (iwhat .eq. 5) then
         call pair_colour_2D(i, j, drx, drz, rr2)
      else if (iwhat .eq. 6) then
         call pair_norm_2D(i, j, drx, drz, rr2)
      else if (iwhat .eq. 7) then
         call pair_div_2D(i, j, drx, drz, rr2)
      else if (iwhat .eq. 10) then
         call pair_wall_2D(i, j, drx, drz, rr2)
      else
         call pair_coh_2D(i, j, drx, drz, rr2)
      endif
      end
