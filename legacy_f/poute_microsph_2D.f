c     poute_microsph_2D -- the Micro-SPH side file of a snapshot:
c     CPART_<ngrab> (ikind 1), CDETPART_<ngrabdet> (2) or CEPART (3),
c     one line per particle (I3, 6E16.8, I3): phase, colour, |n|, unit
c     normal x and z, curvature, |F| (surface-tension force per unit
c     volume) of the step's last force evaluation, and the interface
c     label (1 when the colour lies in [clabel_min, clabel_max]).
c     Spec microsph.md 5; layout in docs/microsph.md.
      subroutine poute_microsph_2D(ikind)
      include 'common.2D'
      integer ikind
      integer i, iu, label
      character*40 fname
      real fmag

      if (ikind .eq. 1) then
         write(fname, '(a,i4.4)') 'CPART_', ngrab
      else if (ikind .eq. 2) then
         write(fname, '(a,i4.4)') 'CDETPART_', ngrabdet
      else
         fname = 'CEPART'
      endif
      iu = 27
      open(iu, file = fname, status = 'replace')
      do i = 1, np
         label = 0
         if (i .gt. nb .and. colour(i) .ge. clabel_min .and.
     &       colour(i) .le. clabel_max) label = 1
         fmag = sqrt(fst_x(i)*fst_x(i) + fst_z(i)*fst_z(i))
         write(iu, '(i3,6e16.8,i3)') iphase(i), colour(i), anorm(i),
     &        unx(i), unz(i), curv(i), fmag, label
      enddo
      close(iu)
      end
