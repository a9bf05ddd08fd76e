c     limiter_betaMinMod_2D -- the beta-minmod limiter of the MUSCL
c     reconstruction: from the two one-sided slopes deli, delj and the
c     pair difference dphi, the increments xli (added at particle i's
c     side) and xlj (subtracted at j's side).  Shared by every Riemann
c     pair routine.  Spec riemann-and-corrections.md 5.2.
      subroutine limiter_betaMinMod_2D(deli, delj, dphi, xli, xlj)
      include 'common.2D'
      real deli, delj, dphi, xli, xlj
      real xlam

      if (delj .gt. 0.) then
         xlam = max(0., min(beta_lim*deli, delj),
     &        min(deli, beta_lim*delj))
         if (xlam .gt. dphi .and. abs(xlam) .gt. 0.) then
            if (deli .gt. delj) then
               xli = dphi*0.5
               xlj = dphi*0.
            else
               xli = dphi*0.
               xlj = dphi*0.5
            endif
         else
            xli = xlam
            xlj = xlam
         endif
      else
         xlam = min(0., max(beta_lim*deli, delj),
     &        max(deli, beta_lim*delj))
         if (xlam .lt. dphi .and. abs(xlam) .gt. 0.) then
            if (deli .lt. delj) then
               xli = dphi*0.5
               xlj = dphi*0.
            else
               xli = dphi*0.
               xlj = dphi*0.5
            endif
         else
            xli = xlam
            xlj = xlam
         endif
      endif
      end
