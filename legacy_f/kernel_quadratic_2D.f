c     kernel_quadratic_2D -- quadratic kernel (Johnson et al.),
c     truncated at q = 2.  Spec algorithm.md 3 and 17.2.
      subroutine kernel_quadratic_2D(drx, drz, rr2, frx, frz, Wab)
      include 'common.2D'
      real(kind_p) drx, drz
      real rr2, frx, frz, Wab
      real rad, qq, fac

      rad = sqrt(rr2)
      qq  = rad/h
      Wab = b1*(0.25*qq*qq - qq + 1.)
      fac = e1*(0.5*qq - 1.)/rad
      frx = fac*drx
      frz = fac*drz
      end
