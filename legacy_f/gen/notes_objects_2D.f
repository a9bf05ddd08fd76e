      subroutine notes_objects_2D
c     ------------------------------------------------------------------
c     One note line on the log for each legacy behaviour of the moving-
c     boundary family that the generated files contain (spec
c     moving-boundaries.md 9): further gates and wavemakers that never
c     move (item 2), fluid that the fill does not keep out of walls,
c     gates and rectangular obstacles (item 3), and the default links of
c     Monaghan walls and gates (item 12).  Called once every particle is
c     placed, before the files are written.
c     ------------------------------------------------------------------
      include 'common_gen.2D'

      if (ngate .gt. 1) write(6,'(A)') ' note: gates 2..'//
     &     trim(fmt_int(ngate))//' are generated but never move:'//
     &     ' only the first gate reaches the solver (spec'//
     &     ' moving-boundaries.md 9 item 2)'
      if (nwm .gt. 1) write(6,'(A)') ' note: wavemakers 2..'//
     &     trim(fmt_int(nwm))//' are generated but never move:'//
     &     ' their data go to fort.66, only the first wavemaker'//
     &     ' reaches the solver (spec moving-boundaries.md 9 item 2)'
      if (iopt_wall .eq. 1 .or. ngate .gt. 0 .or. nrect .gt. 0)
     &     write(6,'(A)') ' note: the fill does not keep fluid out'//
     &     ' of interior walls, gates and rectangular obstacles'//
     &     ' (spec moving-boundaries.md 9 item 3)'
      if (IBC .eq. 1 .and. (iopt_wall .eq. 1 .or. ngate .gt. 0))
     &     write(6,'(A)') ' note: Monaghan walls and gates get the'//
     &     ' legacy default neighbour links: their normals point to'//
     &     ' one side only (spec moving-boundaries.md 9 item 12)'
      end
