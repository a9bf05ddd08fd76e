      subroutine check_position_2D
c     ------------------------------------------------------------------
c     Position check (particle-generation.md 7.5).  All particles are
c     binned into square cells of side 2h whose grid starts at
c     (-4h, -4h).  More than 50 particles in one cell stops the
c     generator (legacy stop).  Pairs in the same or an adjacent cell
c     (E, N, NE, SE) closer than 0.1 dx AND 0.1 dz are reported (a
c     warning only, as in v2.2).  The cells are found by sorting the
c     cell keys, so the check works for any box size.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      double precision h2, x0, z0, adx, adz
      integer*8 kx, kz, nkz, key
      integer i, j, n, ia, ie, jc, ja, je, nmax, nclose, ncrash
      integer ioff, imax
      integer*8 koff(0:4)
      integer ifind

      if (np .lt. 1) return
      h2 = 2.d0*h
      x0 = -4.d0*h
      z0 = -4.d0*h
      do i = 1, np
         x0 = min(x0, xp(i))
         z0 = min(z0, zp(i))
      end do
c     keep the cell borders at -4h + j*2h
      x0 = -4.d0*h - h2*ceiling((-4.d0*h - x0)/h2)
      z0 = -4.d0*h - h2*ceiling((-4.d0*h - z0)/h2)
      nkz = 1
      do i = 1, np
         kz = int((zp(i)-z0)/h2, 8)
         nkz = max(nkz, kz + 3)
      end do
      do i = 1, np
         kx = int((xp(i)-x0)/h2, 8)
         kz = int((zp(i)-z0)/h2, 8)
         ckey(i) = (kx+1)*nkz + kz + 1
         cidx(i) = i
      end do
      call sort_keys(np, ckey, cidx)

c --- particles per cell
      nmax = 0
      imax = 1
      ia = 1
      do while (ia .le. np)
         ie = ia
         do while (ie .lt. np)
            if (ckey(ie+1) .ne. ckey(ia)) exit
            ie = ie + 1
         end do
         if (ie-ia+1 .gt. nmax) then
            nmax = ie-ia+1
            imax = cidx(ia)
         endif
         ia = ie + 1
      end do
      write(6,*) ' position check: at most ', nmax,
     &     ' particles in one 2h cell'
      if (nmax .gt. 50) call gen_fail(ln_coefh,
     &     'smoothing-length coefficient', trim(fmt_int(nmax))//
     &     ' particles in one 2h cell (near x = '//
     &     trim(fmt_real(real(xp(imax),4)))//', z = '//
     &     trim(fmt_real(real(zp(imax),4)))//'): more than 50 is a '//
     &     'legacy stop; reduce the coefficient or remove duplicate '//
     &     'particles')

c --- close pairs: same cell, then E, N, NE, SE
      koff(0) = 0
      koff(1) = nkz
      koff(2) = 1
      koff(3) = nkz + 1
      koff(4) = nkz - 1
      nclose = 0
      ncrash = 0
      do jc = 1, np
         i = cidx(jc)
         key = ckey(jc)
         do ioff = 0, 4
            if (ioff .eq. 0) then
               ja = jc + 1
               je = np
            else
               ja = ifind(np, ckey, key + koff(ioff))
               je = np
            endif
            do n = ja, je
               if (ckey(n) .ne. key + koff(ioff)) exit
               j = cidx(n)
               adx = abs(xp(i) - xp(j))
               adz = abs(zp(i) - zp(j))
               if (adx .lt. 0.1*dx .and. adz .lt. 0.1*dz) then
                  nclose = nclose + 1
                  if (nclose .le. 20) write(6,*) ' particles ',
     &                 min(i,j), max(i,j), ' are closer than the ',
     &                 'threshold'
                  if (adx .lt. 0.01*dx .and. adz .lt. 0.01*dz .and.
     &                 (IBC .eq. 2 .or. i .gt. nb .or. j .gt. nb))
     &                 then
                     ncrash = ncrash + 1
                     if (ncrash .le. 20) write(6,*) ' particles ',
     &                    min(i,j), max(i,j), ' will cause the ',
     &                    'code to crash'
                  endif
               endif
            end do
         end do
      end do
      if (nclose .gt. 0) write(6,*) ' WARNING: ', nclose,
     &     ' pairs closer than 0.1 dx and 0.1 dz (', ncrash,
     &     ' nearly coincident)'
      end
