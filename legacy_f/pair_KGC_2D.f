c     pair_KGC_2D -- one visited pair (i, j) of the KGC matrix pass:
c     subtracts V_j F (x) dx from M_i and V_i F (x) dx from M_j (same
c     sign and separation for both).  Called by pre_celij_KGC_2D and
c     pre_self_KGC_2D.  Spec riemann-and-corrections.md 3.1 step 2.
      subroutine pair_KGC_2D(i, j, drx, drz, rr2)
      include 'common.2D'
      integer i, j
      real(kind_p) drx, drz
      real rr2
      real frx, frz, Wab, ga, gb

      call kernel_2D(drx, drz, rr2, frx, frz, Wab)
      ga = pVol(j)*frx
      gb = pVol(j)*frz
      kgc_M11(i) = kgc_M11(i) - ga*drx
      kgc_M12(i) = kgc_M12(i) - ga*drz
      kgc_M21(i) = kgc_M21(i) - gb*drx
      kgc_M22(i) = kgc_M22(i) - gb*drz
      ga = pVol(i)*frx
      gb = pVol(i)*frz
      kgc_M11(j) = kgc_M11(j) - ga*drx
      kgc_M12(j) = kgc_M12(j) - ga*drz
      kgc_M21(j) = kgc_M21(j) - gb*drx
      kgc_M22(j) = kgc_M22(j) - gb*drz
      end
