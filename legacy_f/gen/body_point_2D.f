      subroutine body_point_2D(k, x, z, xo, zo, ct, st)
c     ------------------------------------------------------------------
c     One particle of floating body k (spec particle-generation.md 4,
c     6.2): the running layout point (x, z) rotated about (xo, zo) by
c     the body angle (cos ct, sin ct), all single:
c       a = x - xo, b = z - zo, x' = a ct - b st, z' = a st + b ct,
c       position (xo + x', zo + z');
c     velocity u = U - Omega (z - Z_c), w = W + Omega (x - X_c) in
c     double with the stored position, rounded to single (Omega
c     anticlockwise, the generator's convention).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer k
      real x, z, xo, zo, ct, st
      real ra, rb, xr, zr, xs, zs

      ra = x - xo
      rb = z - zo
      xr = ra*ct - rb*st
      zr = ra*st + rb*ct
      xs = xo + xr
      zs = zo + zr
      call add_particle(dble(xs), dble(zs))
      up(np) = real(fb_U(k) - fb_Om(k)*(zp(np) - fb_zc(k)), 4)
      wp(np) = real(fb_W(k) + fb_Om(k)*(xp(np) - fb_xc(k)), 4)
      end
