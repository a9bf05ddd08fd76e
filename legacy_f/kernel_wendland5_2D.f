c     kernel_wendland5_2D -- Wendland quintic kernel, truncated at q = 2.
c     Spec algorithm.md 3 and 17.2.  In: separation (drx, drz) (XZ
c     kind) and its square rr2 (single).  Out: W and grad_i W =
c     (frx, frz).  Constants Awen = 0.557/h**2, Bwen = -2.7852/h**3 are
c     set by getdata_2D.
      subroutine kernel_wendland5_2D(drx, drz, rr2, frx, frz, Wab)
      include 'common.2D'
      real(kind_p) drx, drz
      real rr2, frx, frz, Wab
      real rad, qq, wqq1, wqq, wqq2, wqq3, wqq4, fac

      rad  = sqrt(rr2)
      qq   = rad/h
      wqq1 = 2.*qq + 1.
      wqq  = 1. - 0.5*qq
      wqq2 = wqq*wqq
      wqq3 = wqq2*wqq
      wqq4 = wqq3*wqq
      Wab  = Awen*wqq1*wqq4
      fac  = Bwen*qq*wqq3/rad
      frx  = fac*drx
      frz  = fac*drz
      end
