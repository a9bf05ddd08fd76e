c     check_dt_microsph_2D -- with Micro-SPH options, the initial dt
c     (the fixed dt when ivar_dt = 0) must respect the capillary and
c     viscous limits of spec microsph.md 4; else a message naming dt.
      subroutine check_dt_microsph_2D
      include 'common.2D'
      character*40 cval, climit

      if (dt_capillary .gt. 0. .and. dt .gt. dt_capillary) then
         write(cval, '(g15.7)') dt
         write(climit, '(g15.7)') dt_capillary
         call error_2D('INDAT', 30, 'dt', trim(adjustl(cval))//
     &        ' is above the capillary limit 0.25 sqrt(rho0 h^3/'//
     &        '(2 pi sigma)) = '//trim(adjustl(climit)))
      endif
      if (dt_viscous .gt. 0. .and. dt .gt. dt_viscous) then
         write(cval, '(g15.7)') dt
         write(climit, '(g15.7)') dt_viscous
         call error_2D('INDAT', 30, 'dt', trim(adjustl(cval))//
     &        ' is above the viscous limit 0.125 h^2/nu_max = '//
     &        trim(adjustl(climit)))
      endif
      end
