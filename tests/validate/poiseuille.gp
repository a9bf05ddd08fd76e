# poiseuille.gp -- make validate's plot of the thesis Poiseuille case
# (thesis 3.1.1, Figs. 14 and 15): the SPH velocity of every fluid particle
# against the series solution (thesis Eq. 31, sign corrected) at the early
# and the steady snapshot, and the centre velocity against time.
# gnuplot -e "out='FILE.png'" poiseuille.gp
# (data: poiseuille_particles.dat, poiseuille_series.dat, poiseuille_history.dat)
set terminal pngcairo size 1100,450
set output out
set multiplot layout 1,2 title "Poiseuille flow (l = 1 mm, F = 2e-4 m/s^2, nu = 1e-6 m^2/s, 20 x 40 particles)"
set grid

set title "Velocity profiles"; set xlabel "y / l"; set ylabel "u / u_0  (u_0 = F l^2/(8 nu))"
set xrange [0:1]; set yrange [0:1.45]; set key top center maxrows 2
plot "poiseuille_particles.dat" index 0 u 1:2 w p pt 7 ps 0.35 lc rgb "#1f77b4" t "SPH, t = 0.05 s", \
     "poiseuille_series.dat" u 1:2 w l lw 2 lc rgb "#1f77b4" t "series, t = 0.05 s", \
     "poiseuille_particles.dat" index 1 u 1:2 w p pt 7 ps 0.35 lc rgb "#d62728" t "SPH, t = 1 s", \
     "poiseuille_series.dat" u 1:3 w l lw 2 lc rgb "#d62728" t "series, t = 1 s"
set title "Centre velocity (mean of the two middle rows)"; set xlabel "t (s)"
set ylabel "u_c / u_0"; set xrange [0:1.05]; set yrange [0:1.2]; set key bottom right maxrows 3
set y2label "L2 relative error (Eq. 32)"; set y2tics; set y2range [0:0.15]; set ytics nomirror
plot "poiseuille_history.dat" u 1:3 w p pt 7 ps 0.8 t "SPH", \
     "" u 1:4 w l lw 2 t "series", \
     "" u 1:2 axes x1y2 w lp pt 6 ps 0.6 dt 2 t "L2 (right axis)"
unset multiplot
