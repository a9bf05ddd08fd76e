      program SPHYSICSgen_2D
c     ------------------------------------------------------------------
c     Micro-SPH legacy_f: clean-room particle generator compatible with
c     the SPHysics 2D v2.2 generator: BOX and BEACH geometries with
c     interior walls, obstacles, wavemakers and gates.
c
c     Usage, in the run folder:   SPHYSICSgen_2D < deck.txt
c
c     The whole deck is read and validated and every particle is
c     generated in memory before the first file is written, so a bad
c     deck (message on stderr, exit status 1) leaves the folder as it
c     was.  Files written: INDAT, IPART, matlabin, gate, obstacle,
c     wavemaker (fort.66 for further wavemakers), Floating_Bodies.txt,
c     Tsunami_Landslide.txt, Benchmark_4_initialPositions.dat (wedge),
c     NORMALS.init (Monaghan BC), RESTART (start option 2),
c     precision_kind.2D and, when the deck starts with a Micro-SPH
c     block, MICROSPH.  See docs/decks.md and docs/microsph.md.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      real t0, t1

      call cpu_time(t0)
      write(6,'(A)') ' SPHYSICSgen_2D (Micro-SPH legacy_f, BOX '//
     &     'geometry)'
      call gen_init
      call getdata_gen
      call boundary_pressure_2D
      call timestep_checks_2D
      call check_position_2D
      call notes_objects_2D
      call notes_bodies_2D
      if (IBC .eq. 1) call links_default_2D
      if (IBC .eq. 1) call normals_2D

c --- everything is known: write the files
      call write_INDAT
      call write_IPART
      call write_side_files
      if (iopt_RaichlenWedge .eq. 1) call write_wedge_positions_2D
      if (IBC .eq. 1) call write_NORMALS
      call write_precision
      if (i_msph .eq. 1) call write_MICROSPH

      call cpu_time(t1)
      write(6,*) ' nbf  = ', nbf
      write(6,*) ' nbfm = ', nbfm
      write(6,*) ' nb   = ', nb
      write(6,*) ' np   = ', np
      write(6,*) ' h    = ', h
      write(6,*) ' generation CPU time (s) = ', t1-t0
      end
