      subroutine boundary_Dalrymple_2D
c     ------------------------------------------------------------------
c     BOX container for dynamic boundary particles (IBC = 2): two
c     staggered layers per wall (particle-generation.md 3.1), in the
c     order left inner, left outer, right inner, right outer, floor
c     inner, floor outer.  Walls end at L*dz, the right wall is at N*dx
c     and starts at row k0r; the floor height i*dx*tan(beta) is kept in
c     double.  x-periodic: no side walls, floor inner layer i = 1..N;
c     z-periodic: no floor.  The floor is a dalrymple_row_2D.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer k, N, L, ilast

      N = ncx
      L = ncz
c     wall_treatment: the walls of boundary_wall_layers_2D
      if (ms_iwall .ge. 1) return
      if (i_periodicOBs(1) .ne. 1) then
         write(6,*) ' left wall starts at ', np+1
         do k = 0, L
            call add_particle(0.d0, k*dz)
         end do
         do k = 0, L
            call add_particle(-dx/2., (k-0.5)*dz)
         end do
         write(6,*) ' right wall starts at ', np+1
         do k = k0r, L
            call add_particle(N*dx, k*dz)
         end do
         do k = k0r, L
            call add_particle((N+0.5)*dx, (k-0.5)*dz)
         end do
      endif
      if (i_periodicOBs(3) .ne. 1) then
         write(6,*) ' bottom starts at ', np+1
         if (i_periodicOBs(1) .eq. 1) then
            ilast = N
         else
            ilast = N-1
         endif
         call dalrymple_row_2D(ilast, -0.d0, -dz/2., tan_beta)
      endif
      nbf = np
      end
