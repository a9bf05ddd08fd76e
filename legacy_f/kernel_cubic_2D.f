c     kernel_cubic_2D -- cubic spline kernel (Monaghan and Lattanzio),
c     truncated at q = 2.  Spec algorithm.md 3 and 17.2.  In: separation
c     (drx, drz) (XZ kind), rr2 (single).  Out: W and grad_i W.
      subroutine kernel_cubic_2D(drx, drz, rr2, frx, frz, Wab)
      include 'common.2D'
      real(kind_p) drx, drz
      real rr2, frx, frz, Wab
      real rad, qq, tmq, tm2, tm3, q2, q3, fac

      rad = sqrt(rr2)
      qq  = rad/h
      if (rr2 .gt. hh) then
         tmq = 2. - qq
         tm2 = tmq*tmq
         tm3 = tm2*tmq
         Wab = a24*tm3
         fac = c2*tm2/rad
      else
         q2  = qq*qq
         q3  = q2*qq
         Wab = a2*(1. - 1.5*q2 + 0.75*q3)
         fac = (c1*qq + d1*q2)/rad
      endif
      frx = fac*drx
      frz = fac*drz
      end
