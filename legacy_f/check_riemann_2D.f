c     check_riemann_2D -- the INDAT checks of the Riemann options
c     (line 41 iRiemannSolver, 42 iTVD): option 1 (conservative) or 2
c     (non-conservative) only with repulsive (Monaghan) boundaries and
c     the Tait EoS; the conservative formulation only with laminar
c     viscosity and the predictor-corrector or symplectic scheme.  Spec
c     riemann-and-corrections.md 1 (the table of meaningful
c     combinations), 11 #1, #2, #4, #15.
      subroutine check_riemann_2D
      include 'common.2D'

      if (iRiemannSolver .lt. 0 .or. iRiemannSolver .gt. 2)
     &     call indat_bad_2D(41, 'iRiemannSolver', iRiemannSolver,
     &     'must be 0, 1 (conservative) or 2 (non-conservative)')
      if (iRiemannSolver .eq. 0) return
      if (IBC .ne. 1) call indat_bad_2D(41, 'iRiemannSolver',
     &     iRiemannSolver, 'a Riemann solver needs repulsive '//
     &     '(Monaghan) boundaries, INDAT line 5 IBC = 1: the legacy '//
     &     'never calls it with dynamic (Dalrymple) boundaries '//
     &     '(riemann-and-corrections.md 11 #1, #2)')
      if (i_EoS .ne. 1) call indat_bad_2D(41, 'iRiemannSolver',
     &     iRiemannSolver, 'a Riemann solver needs the Tait EoS, '//
     &     'INDAT line 10 i_EoS = 1 '//
     &     '(riemann-and-corrections.md 11 #15)')
      if (iTVD .lt. 0) call indat_bad_2D(42, 'iTVD', iTVD,
     &     'must not be negative')
      if (iRiemannSolver .eq. 1 .and. i_viscos .ne. 2)
     &     call indat_bad_2D(4, 'i_viscos', i_viscos, 'the '//
     &     'conservative Riemann solver needs laminar viscosity (2) '//
     &     '(riemann-and-corrections.md 1)')
      if (iRiemannSolver .eq. 2 .and. i_viscos .eq. 1)
     &     call indat_bad_2D(4, 'i_viscos', i_viscos, 'a Riemann '//
     &     'solver needs laminar viscosity (2 or 3) '//
     &     '(riemann-and-corrections.md 1)')
      if (iRiemannSolver .eq. 1 .and. i_algorithm .ne. 1 .and.
     &     i_algorithm .ne. 3) call indat_bad_2D(2, 'i_algorithm',
     &     i_algorithm, 'the conservative Riemann solver needs the '//
     &     'predictor-corrector (1) or symplectic (3) scheme '//
     &     '(riemann-and-corrections.md 1, 11 #4)')
      if (iRiemannSolver .eq. 1) write(6, '(a)') 'note: conservative'//
     &     ' Riemann solver: as the legacy, the laminar viscous term'//
     &     ' is scaled by the volume instead of the mass, there is no'//
     &     ' wall friction, and the time step takes the momentum rate'//
     &     ' with gravity over sqrt(M) (riemann-and-corrections.md'//
     &     ' 7.5, 7.6, 11 #6)'
      end
