c     SPHYSICS_2D_main -- the SPHYSICS_2D program: chooses the XZ kind
c     of the particle positions at run time and runs the solver built
c     for it.  The legacy generator wrote the kind into the solver's
c     source tree; legacy_f's generator writes it into the run folder
c     as precision_kind.2D (first item: 4 single, 8 double).  Without
c     that file the run is single precision, as for a folder made by
c     the legacy generator.  Both builds of the solver are linked in:
c     SPHYSICS_2D (kind 4) and SPHYSICS_2D_xz8 (kind 8, the same
c     sources with kind_p = 8 and renamed symbols, see Makefile).
      program SPHYSICS_2D_main
      implicit none
      integer kind, ios, nl

      kind = 4
      open(10, file = 'precision_kind.2D', status = 'old',
     &     iostat = ios)
      if (ios .eq. 0) then
         nl = 0
         call read_int_2D(10, 'precision_kind.2D', nl, 'XZ kind', kind)
         close(10)
         if (kind .ne. 4 .and. kind .ne. 8)
     &        call error_2D('precision_kind.2D', nl, 'XZ kind',
     &        'must be 4 (single) or 8 (double)')
      else
         write(6, *) 'precision_kind.2D not found:',
     &        ' single-precision positions'
      endif

      if (kind .eq. 8) then
         write(6, *) 'Positions (XZ) in double precision'
         call SPHYSICS_2D_xz8
      else
         write(6, *) 'Positions (XZ) in single precision'
         call SPHYSICS_2D
      endif
      end
