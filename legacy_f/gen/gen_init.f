      subroutine gen_init
c     ------------------------------------------------------------------
c     Constants of the generator and a defined start state.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer k

      np = 0
      nb = 0
      nbf = 0
      nbfm = 0
      nfill = 0
      dk_lineno = 0
      dk_len = 0
      dk_pos = 1
      dk_trunc = .false.
      dk_mode = 0
      ln_alg = 0
      ln_dbc = 0
      ln_box = 0
      ln_dxdz = 0
      ln_per = 0
      ln_cfg = 0
      ln_fluid = 0
      ln_coefh = 0
      gen_line = 0
      gen_item = 'particle generation'

c     physical constants (Tait EoS, deck-format.md 5), all single
      g = 9.81
      rho0 = 1000.
      gamma = 7.
      expont = 1./gamma
      pi = 4.*atan(1.)
      eps = 0.5
      TE0 = 0.
      vly = 0.
      dy = 0.d0

c     answers that are not asked on every path
      ndt_VerletPerform = 0
      ndt_FilterPerform = 0
      ndt_DBCPerform = 0
      visc_wall = 0.
      iTVD = 0
      beta_lim = 0.
      i_correct = 0
      iopt_wall = 0
      iopt_obst = 0
      iopt_wavemaker = 0
      iopt_gate = 0
      iopt_FB = 0
      iopt_RaichlenWedge = 0
      fX1 = 0.d0
      fX2 = 0.d0
      fZ1 = 0.d0
      fZ2 = 0.d0

c     deck reader: nothing to replay, end of input is an error
      dk_replay = 0
      dk_savlen = 0
      dk_savtr = .false.
      dk_eofok = .false.
      dk_eof = .false.

c     Micro-SPH block: absent; the defaults of docs/microsph.md
      i_msph = 0
      ms_ln_open = 0
      do k = 1, ms_nkey
         ms_ln(k) = 0
      end do
      ms_nph = 1
      ms_icol = 1
      ms_sigma = 0.
      ms_epsn = 0.05
      ms_iadh = 1
      ms_gamma = 0.
      ms_c0 = 0.
      ms_grav(1) = 0.
      ms_grav(2) = -9.81
      ms_body(1) = 0.
      ms_body(2) = 0.
      ms_label(1) = 0.3
      ms_label(2) = 0.5
      ms_nvis = 0
      ms_nbeta = 0
      ms_nrho = 0
      do k = 1, ms_nphmax
         ms_vis(k) = 0.
         ms_beta(k) = 0.
         ms_rho(k) = 0.
      end do
      ms_nreg = 0
      ms_ncyl = 0
      ms_ic1 = 0
      ms_ic2 = -1
      ms_iwall = 0
      ms_eta = 0.
      ms_iw1 = 0
      ms_iw2 = -1
      ms_nexcl = 0

      iopt_gate1 = 0
      iopt_obst1 = 0
      iopt_wm1 = 0
      ngate = 0
      nrect = 0
      ntrap = 0
      i_lasttrap = 0
      nwm = 0
      ln_trap = 0
      vlx1 = 0.
      vlx2 = 0.
      tan_fill = 0.
      x_stale = 0.d0
      ms_uceil = 0.
      ms_off(1) = 0.d0
      ms_off(2) = 0.d0
      g_hyd = g
      nfb = 0
      wd_i1 = 0
      wd_i2 = -1
      tan_wedge = 0.
      end
