c     ac_KGC_2D -- the kernel-gradient correction's matrix pass at the
c     start of a force evaluation: zeroes M and L, sums M over the
c     visited pairs (cell_pairs_2D(9): pre_celij_KGC_2D, pre_self_KGC_2D)
c     and inverts it into L for the fluid particles in the domain
c     (identity otherwise, or when M is ill-conditioned).  Spec
c     riemann-and-corrections.md 3.1, 8.
      subroutine ac_KGC_2D
      include 'common.2D'
      integer i
      real det, rdet

      do i = nstart, np
         kgc_M11(i) = 0.
         kgc_M12(i) = 0.
         kgc_M21(i) = 0.
         kgc_M22(i) = 0.
         kgc_L11(i) = 0.
         kgc_L12(i) = 0.
         kgc_L21(i) = 0.
         kgc_L22(i) = 0.
      enddo

      call cell_pairs_2D(9)

      do i = nstart, np
         if (i .gt. nb .and. iflag(i) .eq. 1) then
            kgc_M12(i) = 0.5*(kgc_M12(i) + kgc_M21(i))
            kgc_M21(i) = kgc_M12(i)
            det = kgc_M11(i)*kgc_M22(i) - kgc_M12(i)*kgc_M21(i)
            if (abs(det) .gt. 0.01 .and. abs(kgc_M11(i)) .gt. 0.25
     &           .and. abs(kgc_M22(i)) .gt. 0.25) then
               rdet = 1./det
               kgc_L11(i) = kgc_M22(i)*rdet
               kgc_L22(i) = kgc_M11(i)*rdet
               kgc_L12(i) = -(kgc_M12(i)*rdet)
               kgc_L21(i) = -(kgc_M21(i)*rdet)
            else
               call kgc_identity_2D(i)
            endif
         else
            call kgc_identity_2D(i)
         endif
      enddo
      end
