c     variable_time_step_2D -- CFL time step from the last force
c     evaluation: dt1 from the largest SPH acceleration (found without
c     gravity, gravity then added), dt2 from the largest sound speed
c     and the viscous monitor visc_dt; dtnew = CFL*min(dt1, dt2), with
c     Micro-SPH options also below the capillary and viscous limits.
c     With floating bodies their particles join both maxima.
c     Spec algorithm.md 10, 17.11; microsph.md 4;
c     floating-bodies.md 2.
      subroutine variable_time_step_2D
      include 'common.2D'
      integer i, i_max, i1
      real fa, fa_max, cs_max, y, s, vb

      fa_max = -1000.
      cs_max = -1000.
      i_max  = -1000
      if (IBC .eq. 1) then
         i1 = nstart
      else
         i1 = nb + 1
      endif
      do i = i1, np
         fa = sqrt(ax(i)*ax(i) + az(i)*az(i))
         if (fa .ge. fa_max) then
            i_max  = i
            fa_max = fa
         endif
         if (cs(i) .ge. cs_max) cs_max = cs(i)
      enddo
      if (num_FB .gt. 0) then
c        floating-body particles: a is their pair sum (a force)
         do i = nbfm + 1, nb
            fa = sqrt(ax(i)*ax(i) + az(i)*az(i))/pm(i)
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

      if (i_microsph .eq. 1) then
c        Micro-SPH: the body force enters like gravity (microsph.md 4)
         if (i_max .gt. 0) then
            y = (ax(i_max) + grx + body_fx)*(ax(i_max) + grx + body_fx)
     &        + (az(i_max) + grz + body_fz)*(az(i_max) + grz + body_fz)
         else
            y = (grx + body_fx)*(grx + body_fx)
     &        + (grz + body_fz)*(grz + body_fz)
         endif
      else if (i_max .gt. 0) then
         y = (ax(i_max) + grx)*(ax(i_max) + grx)
     &     + (az(i_max) + grz)*(az(i_max) + grz)
      else
         y = grx*grx + grz*grz
      endif
      s = y**0.25
      dt1 = sqrt(h)/s
      if (cs_max .gt. 0.) then
         dt2 = h/(cs_max + h*visc_dt)
      else
         dt2 = dt1
      endif
      dtnew = CFL_number*min(dt1, dt2)
      if (i_microsph .eq. 1) then
c        capillary and viscous limits (thesis Eq. 30, microsph.md 4)
         if (dt_capillary .gt. 0.) dtnew = min(dtnew, dt_capillary)
         if (dt_viscous .gt. 0.) dtnew = min(dtnew, dt_viscous)
      endif
      end
