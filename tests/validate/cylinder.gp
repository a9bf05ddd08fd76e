# cylinder.gp -- make validate's plot of the flow around a cylinder (issue
# 6; thesis sec. 3.2.1.1, Fig. 24-26): velocity profiles u(x) along
# z = 0.05 m and z = 0.1 m (the thesis' y), averaged over the measurement
# window, and the time history of the mean fluid velocity and of the drag
# on the boundary over the body force on the fluid (reference: 1).
# gnuplot -e "out='FILE.png'" cylinder.gp (data: cylinder_profiles.dat,
# cylinder_history.dat, written by msph-validate cylinder)
set terminal pngcairo size 1200,450
set output out
set multiplot layout 1,2 title "Flow around a cylinder (R = 0.02 m, x-periodic 0.1 m channel, Morris et al. 1997 parameters)"
set grid
set key top left
set title "Velocity profiles (mean over the window)"
set xlabel "x (m)"; set ylabel "u (10^{-5} m/s)"
set xrange [0:0.1]
set object 1 rect from 0.03, graph 0 to 0.07, graph 1 fc rgb "#e0e0e0" fs solid noborder behind
set label 1 "cylinder (at z = 0.05)" at 0.05, graph 0.05 center
plot "cylinder_profiles.dat" u 1:($2*1e5) w lp pt 7 ps 0.5 lw 2 t "z = 0.05 m (through the cylinder)", \
     "" u 1:($3*1e5) w lp pt 6 ps 0.5 lw 2 t "z = 0.1 m (fluid within dz of the ceiling)"
unset object 1; unset label 1; set autoscale x
set title "History"
set xlabel "t (s)"; set ylabel "mean fluid u (10^{-5} m/s)"
set y2label "D_x / (F M)"; set y2tics; set ytics nomirror
set y2range [0:1.3]; set yrange [0:*]
set key bottom right
plot "cylinder_history.dat" u 1:($2*1e5) w l lw 2 t "mean u", \
     "" u 1:3 axes x1y2 w lp pt 7 ps 0.4 t "drag on cylinder and walls / body force", \
     "" u 1:5 axes x1y2 w l dt 3 t "drag on the cylinder / body force", \
     1 axes x1y2 w l dt 2 lc rgb "black" t "reference: balance (1)"
unset multiplot
