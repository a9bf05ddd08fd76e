c     adhesion_kernel -- the adhesion kernel A(r) with support H = 2h
c     (thesis Eq. 21 model 1, Eq. 23 model 2; the forms and constants of
c     spec microsph.md 3), s = r/H, single precision:
c       model 1: (0.007/H^2) (2 (2s - 1)(1 - s))**0.25   for 1/2 < s <= 1
c       model 2: ((32/pi)/H^3) (1 - s)^3 s^3              for 1/2 < s <= 1
c                ((32/pi)/H^3) (2 (1 - s)^3 s^3 - 1/64)   for 0 < s <= 1/2
c     and 0 elsewhere.  adh_c1 = 0.007/H^2, adh_c2 = (32/pi)/H^3 are set
c     by read_microsph_2D.
      subroutine adhesion_kernel(rad, akern)
      include 'common.2D'
      real rad, akern
      real s, t, t3, s3

      akern = 0.
      s = rad/h_adh
      if (i_adhesion_model .eq. 1) then
         if (s .gt. 0.5 .and. s .le. 1.)
     &        akern = adh_c1*(2.*(2.*s - 1.)*(1. - s))**0.25
      else
         t = 1. - s
         t3 = t*t*t
         s3 = s*s*s
         if (s .gt. 0.5 .and. s .le. 1.) then
            akern = adh_c2*(t3*s3)
         else if (s .gt. 0. .and. s .le. 0.5) then
            akern = adh_c2*(2.*t3*s3 - 1./64.)
         endif
      endif
      end
