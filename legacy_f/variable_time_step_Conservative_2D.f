c     variable_time_step_Conservative_2D -- the next time step of the
c     conservative formulation, from the largest momentum rate net of
c     gravity and the largest sound speed (dt1, dt2, dtnew as for
c     variable_time_step_2D).  Spec riemann-and-corrections.md 7.6
c     (legacy defect 11 #6: gravity included, sqrt of the mass).
      subroutine variable_time_step_Conservative_2D
      include 'common.2D'
      integer i, i_max, i1
      real fa, fa_max, cs_max, tx, tz, s, vb

      fa_max = -1000.
      cs_max = -1000.
      i_max  = -1000
      if (IBC .eq. 1) then
         i1 = nstart
      else
         i1 = nb + 1
      endif
      do i = i1, np
         tx = udot(i) - rhoVol(i)*grx
         tz = wdot(i) - rhoVol(i)*grz
         fa = sqrt(tx*tx + tz*tz)
         if (fa .ge. fa_max) then
            i_max  = i
            fa_max = fa
         endif
         if (cs(i) .ge. cs_max) cs_max = cs(i)
      enddo
      if (num_FB .gt. 0) then
         do i = nbfm + 1, nb
            fa = sqrt(ax(i)*ax(i) + az(i)*az(i))
            if (fa .ge. fa_max) then
               i_max  = i
               fa_max = fa
            endif
            if (cs(i) .ge. cs_max) cs_max = cs(i)
            vb = sqrt(up(i)*up(i) + wp(i)*wp(i))
            if (vb .ge. cs_max) cs_max = vb
         enddo
         if (.not. (fa_max .gt. 0.)) i_max = 0
      endif

c     the momentum rate of a body particle is its force sum ax, az
c     (the body force routine visits the fluid only); its M is m
      if (i_max .gt. nb) then
         s = (udot(i_max)*udot(i_max) + wdot(i_max)*wdot(i_max))**0.25
     &       /sqrt(rhoVol(i_max))
      else if (i_max .gt. 0) then
         s = (ax(i_max)*ax(i_max) + az(i_max)*az(i_max))**0.25
     &       /sqrt(rhoVol(i_max))
      else
         s = (grx*grx + grz*grz)**0.25
      endif
      dt1 = sqrt(h)/s
      if (cs_max .gt. 0.) then
         dt2 = h/(cs_max + h*visc_dt)
      else
         dt2 = dt1
      endif
      dtnew = CFL_number*min(dt1, dt2)
      end
