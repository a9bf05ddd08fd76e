c     ac_prepare_Conservative_2D -- zero the pair-loop sums of particle
c     i for a conservative force evaluation: momentum (ax, az), mass
c     (ar), volume (aVol) and total-energy (aTE) rates.  Spec
c     riemann-and-corrections.md 7.2.
      subroutine ac_prepare_Conservative_2D(i)
      include 'common.2D'
      integer i

      ax(i)   = 0.
      az(i)   = 0.
      ar(i)   = 0.
      aVol(i) = 0.
      aTE(i)  = 0.
      end
