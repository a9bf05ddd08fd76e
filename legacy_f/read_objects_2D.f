c     read_objects_2D -- reads the flags of the moving-object files
c     gate, wavemaker, Tsunami_Landslide.txt and Floating_Bodies.txt
c     (all four must exist).  Gates, wavemakers, sliding wedges and
c     floating bodies are outside legacy_f's scope: a flag of 1 stops
c     the run with a message.  Spec file-formats.md 2.4-2.7.
      subroutine read_objects_2D
      include 'common.2D'
      character*24 files(4)
      integer k, nl, iflg, ios
      data files /'gate', 'wavemaker', 'Tsunami_Landslide.txt',
     &     'Floating_Bodies.txt'/

      do k = 1, 4
         open(15, file = files(k), status = 'old', iostat = ios)
         if (ios .ne. 0) call error_2D(files(k), 0, files(k),
     &        'cannot open the file (written by SPHYSICSgen_2D)')
         nl = 0
         call read_int_2D(15, files(k), nl, 'object flag', iflg)
         close(15)
         if (iflg .eq. 1) call error_2D(files(k), nl, 'object flag',
     &        '1: moving objects and floating bodies are not'//
     &        ' supported by legacy_f')
      enddo
      end
