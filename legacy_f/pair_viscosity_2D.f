c     pair_viscosity_2D -- the viscosity (nu or alpha) of the pair (i, j)
c     when the Micro-SPH phases have different ones (spec microsph.md 1):
c     the mean of the two phases' values for a fluid pair, the fluid
c     particle's own value for a fluid-boundary pair.
      subroutine pair_viscosity_2D(i, j)
      include 'common.2D'
      integer i, j

      if (i .gt. nb .and. j .gt. nb) then
         visc_pair = 0.5*(visc_phase(iphase(i)) + visc_phase(iphase(j)))
      else if (i .gt. nb) then
         visc_pair = visc_phase(iphase(i))
      else
         visc_pair = visc_phase(iphase(j))
      endif
      end
