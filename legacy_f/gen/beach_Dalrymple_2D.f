      subroutine beach_Dalrymple_2D
c     ------------------------------------------------------------------
c     BEACH container, Dalrymple BC (spec particle-generation.md 5.2,
c     moving-boundaries.md 8.6), two staggered layers each: the left
c     wall (only without an announced wavemaker), the right wall at
c     N dx from row k0r (the slope top), the flat floor over 0..N1
c     (inner i = 1..N1-1, outer i = 0..N1-1) and, for beta > 0, the
c     slope from N1 (inner i = N1+1..N-1, outer i = N1..N-1) at the
c     height ((i-N1) dx) tan(beta); no inner point at the toe.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer i, k, N, L, N1
      double precision hz

      N = ncx
      L = ncz
      N1 = nint(vlx1/dx)
      if (iopt_wm1 .ne. 1) then
         write(6,*) ' left wall starts at ', np+1
         do k = 0, L
            call add_particle(0.d0, k*dz)
         end do
         do k = 0, L
            call add_particle(-dx/2., (k-0.5)*dz)
         end do
      endif
      write(6,*) ' right wall starts at ', np+1
      do k = k0r, L
         call add_particle(N*dx, k*dz)
      end do
      do k = k0r, L
         call add_particle((N+0.5)*dx, (k-0.5)*dz)
      end do
      write(6,*) ' bottom starts at ', np+1
      do i = 1, N1-1
         call add_particle(i*dx, -0.d0 + (i*dx)*0.)
      end do
      do i = 0, N1-1
         call add_particle((i+0.5)*dx, -0.d0 + (i*dx)*0. - dz/2.)
      end do
      if (beta .gt. 0.) then
         write(6,*) ' slope starts at ', np+1
         do i = N1+1, N-1
            hz = -0.d0 + ((i-N1)*dx)*tan_beta
            call add_particle(i*dx, hz)
         end do
         do i = N1, N-1
            hz = -0.d0 + ((i-N1)*dx)*tan_beta
            call add_particle((i+0.5)*dx, hz - dz/2.)
         end do
      endif
      nbf = np
      end
