      subroutine boundary_wall_layers_2D
c     ------------------------------------------------------------------
c     wall_treatment adami or morris (docs/microsph.md, "Wall
c     treatment"): the wall particles that fill the kernel support
c     outside the BOX walls and the ceiling.  The Dalrymple walls
c     (particle-generation.md 3.1) are points of one staggered lattice,
c     A = (i dx, k dz) and B = ((i+1/2) dx, (k+1/2) dz); every lattice
c     point within idepth spacings outside the box (x-periodic: below
c     the floor and above the ceiling only) that is neither inside the
c     box nor a legacy wall point is added (wall_skip_2D), row by row
c     from the bottom, in x order, positions in double.  Mass, density
c     and pressure as for every Dalrymple wall particle
c     (boundary_pressure_2D); the points above the ceiling line move
c     with the lid.  Nothing without the keyword.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer idepth
c     the wall thickness in spacings: fills the support 2h of a fluid
c     row half a spacing from the wall line for h <= 2.25 dz
      parameter (idepth = 4)
      integer ktop, ir, ib, k, i, i0, i1
      logical wall_skip_2D
      double precision x, z

      if (ms_iwall .lt. 1) return
      if (ms_ln(15) .gt. 0) then
         ktop = ncz + idepth
      else
         ktop = ncz
      endif
      gen_item = 'wall_treatment'
      gen_line = ms_ln(18)
      write(6,*) ' wall layers start at ', np+1
      ms_iw1 = np + 1
      do ir = -2*idepth, 2*ktop
         ib = iand(ir, 1)
         if (ib .eq. 1) then
            k = (ir - 1)/2
         else
            k = ir/2
         endif
         if (ib .eq. 1 .and. k .ge. ktop) goto 20
         if (i_periodicOBs(1) .eq. 1) then
            i0 = 1 - ib
            i1 = ncx - ib
         else
            i0 = -idepth
            i1 = ncx + idepth - ib
         endif
         do i = i0, i1
            if (.not. wall_skip_2D(ib, i, k)) then
               if (ib .eq. 1) then
                  x = (i + 0.5d0)*dx
                  z = (k + 0.5d0)*dz
               else
                  x = i*dx
                  z = k*dz
               endif
               call add_particle(x, z)
            endif
         end do
      end do
 20   continue
      ms_iw2 = np
      nbf = np
      end

      logical function wall_skip_2D(ib, i, k)
c     ------------------------------------------------------------------
c     .true. when the lattice point (i, k) of kind ib (0 A, 1 B) is a
c     legacy wall point or lies inside the box (boundary_wall_layers_2D)
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer ib, i, k
      logical per, ceil

      per = i_periodicOBs(1) .eq. 1
      ceil = ms_ln(15) .gt. 0
      wall_skip_2D = .true.
      if (ib .eq. 0) then
         if (k .gt. 0 .and. k .lt. ncz .and.
     &        (per .or. (i .gt. 0 .and. i .lt. ncx))) return
         if (k .ge. 0 .and. k .le. ncz .and. .not. per .and.
     &        (i .eq. 0 .or. i .eq. ncx)) return
         if (k .eq. 0 .or. (ceil .and. k .eq. ncz)) then
            wall_skip_2D = per .or. (i .gt. 0 .and. i .lt. ncx)
            return
         endif
      else
         if (k .ge. 0 .and. k .le. ncz-1 .and.
     &        (per .or. (i .ge. 0 .and. i .le. ncx-1))) return
         if (k .ge. -1 .and. k .le. ncz-1 .and. .not. per .and.
     &        (i .eq. -1 .or. i .eq. ncx)) return
         if (k .eq. -1 .or. (ceil .and. k .eq. ncz)) then
            wall_skip_2D = per .or. (i .ge. 0 .and. i .le. ncx-1)
            return
         endif
      endif
      wall_skip_2D = .false.
      end
