c     kernel_2D -- the run's kernel, selected at run time by i_kernel
c     (the legacy build linked one kernel_*_2D file instead; spec
c     deck-format.md 7).  Same arguments as the kernel routines.
      subroutine kernel_2D(drx, drz, rr2, frx, frz, Wab)
      include 'common.2D'
      real(kind_p) drx, drz
      real rr2, frx, frz, Wab

      if (i_kernel .eq. 5) then
         call kernel_wendland5_2D(drx, drz, rr2, frx, frz, Wab)
      else if (i_kernel .eq. 3) then
         call kernel_cubic_2D(drx, drz, rr2, frx, frz, Wab)
      else if (i_kernel .eq. 2) then
         call kernel_quadratic_2D(drx, drz, rr2, frx, frz, Wab)
      else
         call kernel_gaussian_2D(drx, drz, rr2, frx, frz, Wab)
      endif
      end
