# couette.gp -- make validate's plot of the start-up Couette case (issue
# 16): the SPH velocity of every fluid particle against the series solution
# at four snapshots, and the rms error of each snapshot against time.
# gnuplot -e "out='FILE.png'" couette.gp
# (data: couette_particles.dat, couette_series.dat, couette_history.dat)
set terminal pngcairo size 1100,450
set output out
set multiplot layout 1,2 title "Start-up Couette flow (l = 1 mm, U = 2.5e-5 m/s, nu = 1e-6 m^2/s, 20 x 40 particles)"
set grid
set title "Velocity profiles"; set xlabel "y / l"; set ylabel "u / U"
set xrange [0:1]; set yrange [-0.05:1.05]; set key top left
plot for [k=0:3] "couette_particles.dat" index k u 1:2 w p pt 7 ps 0.35 t sprintf("SPH, snapshot %d", k+1), \
     for [k=2:5] "couette_series.dat" u 1:k w l lw 2 t sprintf("series %d", k-1)
set title "rms(u(SPH) - u)/U per snapshot"; set xlabel "t (s)"; set ylabel "rms / U"
set xrange [0:1.05]; set autoscale y; set key top right
plot "couette_history.dat" u 1:2 w lp pt 7 ps 0.6 t "SPH"
unset multiplot
