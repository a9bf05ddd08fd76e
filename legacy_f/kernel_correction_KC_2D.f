c     kernel_correction_KC_2D -- the kernel correction's share of one
c     visited pair (i, j) of the force evaluation: the sums S of W V
c     over the fluid partners.  Called by every force pair routine right
c     after its kernel evaluation when i_kernelcorrection = 1.  Spec
c     riemann-and-corrections.md 2 (the unused sum R is not kept).
      subroutine kernel_correction_KC_2D(i, j, Wab)
      include 'common.2D'
      integer i, j
      real Wab

      if (j .gt. nb) kc_sum(i) = kc_sum(i) + Wab*pVol(j)
      if (i .gt. nb) kc_sum(j) = kc_sum(j) + Wab*pVol(i)
      end
