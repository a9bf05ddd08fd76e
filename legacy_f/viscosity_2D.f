c     viscosity_2D -- the run's viscosity model, selected at run time by
c     i_viscos (1 artificial, 2 laminar, 3 laminar + SPS; the legacy
c     build linked one viscosity_*_2D file instead).  (frx, frz) is
c     the kernel gradient of i, (frxj, frzj) that of j: equal but under
c     KGC (riemann-and-corrections.md 3.2).
      subroutine viscosity_2D(i, j, drx, drz, rr2, dux, dwz, frx, frz,
     &     frxj, frzj, dot, rhobar, robar, cbar, termi, termj)
      include 'common.2D'
      integer i, j
      real(kind_p) drx, drz
      real rr2, dux, dwz, frx, frz, frxj, frzj, dot, rhobar, robar, cbar
      real termi, termj

      if (i_viscos .eq. 1) then
         call viscosity_artificial_2D(i, j, drx, drz, rr2, dux, dwz,
     &        frx, frz, frxj, frzj, dot, rhobar, robar, cbar, termi,
     &        termj)
      else if (i_viscos .eq. 2) then
         call viscosity_laminar_2D(i, j, drx, drz, rr2, dux, dwz,
     &        frx, frz, frxj, frzj, dot, rhobar, robar, cbar, termi,
     &        termj)
      else
         call viscosity_laminar_SPS_2D(i, j, drx, drz, rr2, dux, dwz,
     &        frx, frz, frxj, frzj, dot, rhobar, robar, cbar, termi,
     &        termj)
      endif
      end
