c     kernel_gaussian_2D -- Gaussian kernel, truncated at q = 2 like the
c     others.  Spec algorithm.md 3 and 17.2 (exp is the single-precision
c     library function).
      subroutine kernel_gaussian_2D(drx, drz, rr2, frx, frz, Wab)
      include 'common.2D'
      real(kind_p) drx, drz
      real rr2, frx, frz, Wab
      real rad, qq, ex, fac

      rad = sqrt(rr2)
      qq  = rad/h
      ex  = exp(-qq*qq)
      Wab = a2*ex
      fac = f1*qq*ex/rad
      frx = fac*drx
      frz = fac*drz
      end
