      subroutine boundary_ceiling_2D
c     ------------------------------------------------------------------
c     Micro-SPH ceiling (docs/microsph.md, "Deck extension"; spec
c     microsph.md 5 and 6: a ceiling like the floor, a moving lid): a
c     top wall at z = L*dz, the top of the side walls, laid out like the
c     Dalrymple BOX floor (particle-generation.md 3.1) mirrored: inner
c     layer (i*dx, L*dz), i = 1..N-1 (x-periodic: 1..N), then outer
c     layer ((i+1/2)*dx, L*dz + dz/2), i = 0..N-1.  Placed right after
c     the floor, so its particles ms_ic1..ms_ic2 are fixed boundaries;
c     boundary_pressure_2D gives them u = U (ms_uceil), w = 0 and the
c     density, pressure and mass of every boundary particle.  Nothing
c     without the ceiling keyword.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer ilast

      if (ms_ln(15) .eq. 0 .or. ms_iwall .ge. 1) return
      gen_item = 'ceiling'
      gen_line = ms_ln(15)
      if (i_periodicOBs(1) .eq. 1) then
         ilast = ncx
      else
         ilast = ncx-1
      endif
      write(6,*) ' ceiling starts at ', np+1
      ms_ic1 = np + 1
      call dalrymple_row_2D(ilast, ncz*dz, dz/2., 0.)
      ms_ic2 = np
      nbf = np
      end
