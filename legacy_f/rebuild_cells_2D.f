c     rebuild_cells_2D -- cell lists for a force evaluation: the moving
c     boundary particles nbf+1..nb are re-appended to the kept lists of
c     the fixed ones, and the fluid lists are rebuilt from scratch from
c     the particles still in the domain.  Spec algorithm.md 5.1.
      subroutine rebuild_cells_2D
      include 'common.2D'

      if (nb .gt. nbf) then
         call keep_list_2D(2)
         call divide_2D(nbf + 1, nb, 1)
      endif
      call ini_divide_2D(2)
      call divide_2D(nb + 1, np, 2)
      end
