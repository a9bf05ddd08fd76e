      subroutine beach_Monaghan_2D
c     ------------------------------------------------------------------
c     BEACH container, Monaghan BC (spec moving-boundaries.md 8.6),
c     single layers with links, each segment its own open polyline:
c     left wall (only without an announced wavemaker, linked as the
c     BOX left wall), right wall from row k0r (forward), flat floor
c     i = 0..M1 at z = 0 with M1 = int(vlx1/dx) (forward), slope
c     i = M1+1..N at ((i-M1-1) dx) tan(beta) (forward).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer i, k, N, L, M1, ia

      N = ncx
      L = ncz
      M1 = int(vlx1/dx)
      if (iopt_wm1 .ne. 1) then
         write(6,*) ' left wall starts at ', np+1
         ia = np + 1
         do k = 0, L
            call add_particle(0.d0, k*dz)
         end do
         call link_chain_2D(ia, np, -1)
      endif
      write(6,*) ' right wall starts at ', np+1
      ia = np + 1
      do k = k0r, L
         call add_particle(N*dx, k*dz)
      end do
      call link_chain_2D(ia, np, 1)
      write(6,*) ' bottom starts at ', np+1
      ia = np + 1
      do i = 0, M1
         call add_particle(i*dx, 0.d0)
      end do
      call link_chain_2D(ia, np, 1)
      write(6,*) ' slope starts at ', np+1
      ia = np + 1
      do i = M1+1, N
         call add_particle(i*dx, ((i-M1-1)*dx)*tan_beta)
      end do
      call link_chain_2D(ia, np, 1)
      nbf = np
      end
