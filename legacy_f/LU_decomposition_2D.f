c     LU_decomposition_2D -- first column of the inverse of the 3x3
c     MLS moment matrix amat of particle i: the singularity tests, a
c     Crout factorisation (L with the diagonal, U unit upper, no
c     pivoting) and the forward/backward solve with b = e1, all in
c     single precision.  Singular matrices give (1/a11, 0, 0).
c     Spec algorithm.md 8, 17.14 (MLS step 3).
      subroutine LU_decomposition_2D(amat, a11, i, beta0, beta1x,
     &     beta1z)
      include 'common.2D'
      real amat(3, 3), a11, beta0, beta1x, beta1z
      integer i
      real el(3, 3), eu(3, 3), yv(3), xv(3), bvec(3)
      real amax, smin, srow, sig, dmin, dmax
      integer k, l, m, n, ising

      ising = 0
      amax = 0.
      smin = 1.e9
      do k = 1, 3
         srow = 0.
         do l = 1, 3
            if (abs(amat(k, l)) .gt. amax) amax = abs(amat(k, l))
            srow = srow + abs(amat(k, l))
         enddo
         if (srow .lt. smin) smin = srow
      enddo
      if (amax .lt. 1.e-8 .or. smin .lt. 1.e-16) ising = 1

      if (ising .eq. 0) then
         do k = 1, 3
            do l = 1, 3
               el(k, l) = 0.
               eu(k, l) = 0.
            enddo
         enddo
         do k = 1, 3
            el(k, 1) = amat(k, 1)
         enddo
         do l = 1, 3
            eu(1, l) = amat(1, l)/el(1, 1)
         enddo
         do l = 2, 3
            do k = l, 3
               sig = 0.
               do n = 1, l - 1
                  sig = sig + el(k, n)*eu(n, l)
               enddo
               el(k, l) = amat(k, l) - sig
            enddo
            eu(l, l) = 1.
            do m = l + 1, 3
               sig = 0.
               do n = 1, l - 1
                  sig = sig + el(l, n)*eu(n, m)
               enddo
               eu(l, m) = (amat(l, m) - sig)/el(l, l)
            enddo
         enddo
         dmin = 1.e8
         dmax = -1.e8
         do k = 1, 3
            if (el(k, k) .lt. dmin) dmin = el(k, k)
            if (el(k, k) .gt. dmax) dmax = el(k, k)
         enddo
         if (abs(dmin) .lt. 1.e-14*abs(dmax)) ising = 1
      endif

      if (ising .eq. 1) then
         if (a11 .eq. 0.) then
            write(0, *) 'SPHYSICS_2D: MLS filter: singular moment',
     &           ' matrix with a11 = 0 for particle ', i
            call exit(1)
         endif
         beta0  = 1./a11
         beta1x = 0.
         beta1z = 0.
         return
      endif

      bvec(1) = 1.
      bvec(2) = 0.
      bvec(3) = 0.
      yv(1) = bvec(1)/el(1, 1)
      do k = 2, 3
         sig = 0.
         do n = 1, k - 1
            sig = sig + el(k, n)*yv(n)
         enddo
         yv(k) = (bvec(k) - sig)/el(k, k)
      enddo
      xv(3) = yv(3)
      do k = 2, 1, -1
         sig = 0.
         do n = k + 1, 3
            sig = sig + eu(k, n)*xv(n)
         enddo
         xv(k) = yv(k) - sig
      enddo
      beta0  = xv(1)
      beta1x = xv(2)
      beta1z = xv(3)
      end
