c     kgc_identity_2D -- L := identity for particle i (boundary and lost
c     particles, ill-conditioned matrices).  Spec
c     riemann-and-corrections.md 3.1 step 3.
      subroutine kgc_identity_2D(i)
      include 'common.2D'
      integer i

      kgc_L11(i) = 1.
      kgc_L12(i) = 0.
      kgc_L21(i) = 0.
      kgc_L22(i) = 1.
      end
