c     pair_coh_2D -- wall adhesion of a fluid-boundary pair and cohesion
c     of a fluid pair of one phase (thesis Eqs. 20-23, spec microsph.md
c     3): a_f += beta m_b A(r) (x_b - x_f)/r pulls the fluid particle f
c     towards the boundary particle b (beta of f's phase); a fluid pair
c     of one phase gets gamma m A(r) (x_other - x_self)/r each.  The
c     factor (beta m A)/r is formed in single, then times the separation.
      subroutine pair_coh_2D(i, j, drx, drz, rr2)
      include 'common.2D'
      integer i, j
      real(kind_p) drx, drz
      real rr2
      real rad, akern, fac, coef_i

      rad = sqrt(rr2)
      if (i .le. nb) then
c        boundary i, fluid j: j pulled towards i (x_i - x_j = drx)
         coef_i = beta_phase(iphase(j))
         if (coef_i .eq. 0.) return
         call adhesion_kernel(rad, akern)
         fac = coef_i*pm(i)*akern/rad
         ax(j) = ax(j) + fac*drx
         az(j) = az(j) + fac*drz
      else if (j .le. nb) then
c        fluid i, boundary j: i pulled towards j (x_j - x_i = -drx)
         coef_i = beta_phase(iphase(i))
         if (coef_i .eq. 0.) return
         call adhesion_kernel(rad, akern)
         fac = coef_i*pm(j)*akern/rad
         ax(i) = ax(i) - fac*drx
         az(i) = az(i) - fac*drz
      else if (gamma_coh .ne. 0. .and. iphase(i) .eq. iphase(j)) then
         call adhesion_kernel(rad, akern)
         fac = gamma_coh*pm(j)*akern/rad
         ax(i) = ax(i) - fac*drx
         az(i) = az(i) - fac*drz
         fac = gamma_coh*pm(i)*akern/rad
         ax(j) = ax(j) + fac*drx
         az(j) = az(j) + fac*drz
      endif
      end
