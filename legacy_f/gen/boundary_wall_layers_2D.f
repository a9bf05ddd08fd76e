      subroutine boundary_wall_layers_2D
c     ------------------------------------------------------------------
c     wall_treatment adami or morris (docs/microsph.md, "Wall
c     treatment"): the walls of the box, in place of the Dalrymple
c     two-layer walls (boundary_Dalrymple_2D and boundary_ceiling_2D
c     place nothing with the keyword).  The wall particles tile the
c     solid outside the box, to a depth of idepth spacings, with cells
c     of sx = dx/m by sz = dz/m (m = 1 SC lattice, 2 BCC): one
c     particle at the centre ((i+1/2) sx, (k+1/2) sz) of every cell
c     outside the box 0..N dx, 0..L dz (x-periodic: below the floor
c     and above the ceiling only; no ceiling: nothing above L dz).
c     The wall surfaces are the box sides, the corners are closed; the
c     x range N dx - sx makes the legacy period N dx for both lattices.
c     Row by row from the bottom, in x order, positions in double;
c     boundary_pressure_2D gives them the mass rho dx dz/m**2 and u = U
c     above the ceiling line within 0..N dx (the lid).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer idepth
c     the wall thickness in spacings: fills the support 2h of a fluid
c     row half a spacing from the wall for h <= 2.25 dz
      parameter (idepth = 4)
      integer m, id, k1, i0, i1, i, k
      logical per, inx, inz
      double precision sx, sz

      if (ms_iwall .lt. 1) return
      per = i_periodicOBs(1) .eq. 1
      m = 1
      if (lattice .eq. 2) m = 2
      id = idepth*m
      sx = dx/m
      sz = dz/m
      if (ms_ln(15) .gt. 0) then
         k1 = ncz*m + id - 1
      else
         k1 = ncz*m - 1
      endif
      if (per) then
         i0 = 0
         i1 = ncx*m - 1
      else
         i0 = -id
         i1 = ncx*m + id - 1
      endif
      gen_item = 'wall_treatment'
      gen_line = ms_ln(18)
      write(6,*) ' walls start at ', np+1
      ms_iw1 = np + 1
      do k = -id, k1
         do i = i0, i1
            inx = i .ge. 0 .and. i .le. ncx*m - 1
            inz = k .ge. 0 .and. k .le. ncz*m - 1
            if (.not. (inx .and. inz))
     &           call add_particle((i + 0.5d0)*sx, (k + 0.5d0)*sz)
         end do
      end do
      ms_iw2 = np
      nbf = np
      end
