      subroutine write_precision
c     ------------------------------------------------------------------
c     precision_kind.2D (Micro-SPH addition): the XZ kind the solver
c     must use for positions, from the last deck answer (1 -> 4,
c     2 -> 8).  One line; the solver reads the first integer
c     list-directed.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer iu, kind_xz

      if (i_Precision .eq. 2) then
         kind_xz = 8
      else
         kind_xz = 4
      endif
      iu = 25
      call open_out(iu, 'precision_kind.2D')
      write(iu,'(I12,A)') kind_xz, '   XZ kind of the solver '//
     &     'positions: 4 single, 8 double (deck answer 1 / 2)'
      close(iu)
      end
