c     kernel_correction_KGC_2D -- the corrected kernel gradients of a
c     visited pair (i, j): on entry (frx, frz) = the uncorrected F, on
c     return (frx, frz) = G_i = L_i F and (frxj, frzj) = G_j = L_j F.
c     Called by every force pair routine right after its kernel
c     evaluation when i_kernelcorrection = 2.  Spec
c     riemann-and-corrections.md 3.2.
      subroutine kernel_correction_KGC_2D(i, j, frx, frz, frxj, frzj)
      include 'common.2D'
      integer i, j
      real frx, frz, frxj, frzj
      real fx, fz

      fx = frx
      fz = frz
      frx  = kgc_L11(i)*fx + kgc_L12(i)*fz
      frz  = kgc_L21(i)*fx + kgc_L22(i)*fz
      frxj = kgc_L11(j)*fx + kgc_L12(j)*fz
      frzj = kgc_L21(j)*fx + kgc_L22(j)*fz
      end
