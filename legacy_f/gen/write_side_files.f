      subroutine write_side_files
c     ------------------------------------------------------------------
c     The small files of the generator (file-formats.md 2.4 - 2.9):
c     matlabin, gate, obstacle, wavemaker, Floating_Bodies.txt,
c     Tsunami_Landslide.txt (list-directed), and RESTART for start
c     option 2.  With the legacy_f scope every object flag is 0.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer iu

      iu = 24
      call open_out(iu, 'matlabin')
      write(iu,*) np
      write(iu,*) vlx
      write(iu,*) vly
      write(iu,*) vlz
      write(iu,*) out
      write(iu,*) nb
      write(iu,*) nbf
      close(iu)

      if (i_restartRun .eq. 2) then
         call open_out(iu, 'RESTART')
         write(iu,'(I8,E16.8,I8,E16.8)') 0, 0.0, 0, dt
         close(iu)
      endif

      call open_out(iu, 'gate')
      write(iu,*) iopt_gate
      close(iu)

      call open_out(iu, 'obstacle')
      write(iu,*) iopt_obst
      close(iu)

      call open_out(iu, 'wavemaker')
      write(iu,*) iopt_wavemaker
      close(iu)

      call open_out(iu, 'Floating_Bodies.txt')
      write(iu,*) iopt_FB
      write(iu,*) nbfm
      close(iu)

      call open_out(iu, 'Tsunami_Landslide.txt')
      write(iu,*) iopt_RaichlenWedge
      close(iu)
      end
