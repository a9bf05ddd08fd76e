c     ac_prepare_2D -- per-particle preparation of a force evaluation
c     for particle i: p/rho**2 and zeroed accumulators.  Spec
c     algorithm.md 5.3, 17.4.
      subroutine ac_prepare_2D(i)
      include 'common.2D'
      integer i

      pr(i)   = p(i)/(rhop(i)*rhop(i))
      ax(i)   = 0.
      az(i)   = 0.
      ar(i)   = 0.
      xcor(i) = 0.
      zcor(i) = 0.
      aTE(i)  = 0.
      end
