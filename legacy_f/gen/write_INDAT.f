      subroutine write_INDAT
c     ------------------------------------------------------------------
c     INDAT: 47 lines, one value per line, list-directed (gfortran
c     layout) except dx, dy, dz in ES13.7 (file-formats.md 2.1,
c     deck-format.md 6).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer iu

      iu = 21
      call open_out(iu, 'INDAT')
      write(iu,*) i_kernel
      write(iu,*) i_algorithm
      write(iu,*) i_densityFilter
      write(iu,*) i_viscos
      write(iu,*) IBC
      write(iu,*) i_periodicOBs(1)
      write(iu,*) i_periodicOBs(2)
      write(iu,*) i_periodicOBs(3)
      write(iu,*) lattice
      write(iu,*) i_EoS
      write(iu,*) h_SWL
      write(iu,*) B
      write(iu,*) gamma
      write(iu,*) coef
      write(iu,*) eps
      write(iu,*) rho0
      write(iu,*) viscos_val
      write(iu,*) visc_wall
      write(iu,*) vlx
      write(iu,*) vly
      write(iu,*) vlz
      write(iu,'(ES13.7)') dx
      write(iu,'(ES13.7)') dy
      write(iu,'(ES13.7)') dz
      write(iu,*) h
      write(iu,*) np
      write(iu,*) nb
      write(iu,*) nbf
      write(iu,*) ivar_dt
      write(iu,*) dt
      write(iu,*) tmax
      write(iu,*) out
      write(iu,*) trec_ini
      write(iu,*) dtrec_det
      write(iu,*) t_sta_det
      write(iu,*) t_end_det
      write(iu,*) i_restartRun
      write(iu,*) CFL_number
      write(iu,*) TE0
      write(iu,*) i_kernelcorrection
      write(iu,*) iRiemannSolver
      write(iu,*) iTVD
      write(iu,*) beta_lim
      write(iu,*) i_vort
      write(iu,*) ndt_VerletPerform
      write(iu,*) ndt_FilterPerform
      write(iu,*) ndt_DBCPerform
      close(iu)
      end
