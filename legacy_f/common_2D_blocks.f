c     common_2D_blocks -- a BLOCK DATA unit naming every COMMON block of
c     common.2D, so that a program defines the blocks whichever routines
c     it links (hybrid builds replace Fortran routines by C twins that
c     only refer to the blocks).  No initial values: the blocks start
c     zeroed, as the solver expects.
      block data common_2D_blocks
      include 'common.2D'
      end
