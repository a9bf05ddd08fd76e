      subroutine boundary_Monaghan_2D
c     ------------------------------------------------------------------
c     BOX container for repulsive-force boundaries (IBC = 1): one layer
c     per wall with neighbour links (particle-generation.md 3.2):
c       left wall  (0, k dz), k = 0..L: previous = above, next = below
c       right wall (N dx, k dz), k = k0r..L: previous = below,
c                  next = above
c       floor      (i dx, i dx tan(beta)), i = 0..N: previous = left,
c                  next = right
c     an end point links to itself.  x-periodic: no walls, the floor
c     whole, both ends self-linked (particle-generation.md 3.2; G15,
c     G16, W14).  z-periodic: no floor.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer i, k, N, L, ia, ie, j

      N = ncx
      L = ncz
      if (i_periodicOBs(1) .ne. 1) then
         write(6,*) ' left wall starts at ', np+1
         ia = np + 1
         do k = 0, L
            call add_particle(0.d0, k*dz)
         end do
         ie = np
         do j = ia, ie
            iprev(j) = min(j+1, ie)
            inext(j) = max(j-1, ia)
         end do
         write(6,*) ' right wall starts at ', np+1
         ia = np + 1
         do k = k0r, L
            call add_particle(N*dx, k*dz)
         end do
         ie = np
         do j = ia, ie
            iprev(j) = max(j-1, ia)
            inext(j) = min(j+1, ie)
         end do
      endif
      if (i_periodicOBs(3) .ne. 1) then
         write(6,*) ' bottom starts at ', np+1
         ia = np + 1
         do i = 0, N
            call add_particle(i*dx, (i*dx)*tan_beta)
         end do
         ie = np
         do j = ia, ie
            iprev(j) = max(j-1, ia)
            inext(j) = min(j+1, ie)
         end do
      endif
      nbf = np
      end
