# cavity_re100.gp -- make validate's plot of the lid-driven cavity at
# Re = 100 (thesis 3.1.2, Fig. 19): u along the vertical centreline and w
# along the horizontal centreline, over the lid speed, against Ghia, Ghia &
# Shin 1982; and the history of the deviation and of the mean speed.
# gnuplot -e "out='FILE.png'" cavity_re100.gp
# (data: cavity_u.dat, cavity_w.dat, cavity_ghia_u.dat, cavity_ghia_w.dat,
#  cavity_history.dat)
set terminal pngcairo size 1500,450
set output out
set multiplot layout 1,3 title "Lid-driven cavity, Re = 100 (l = 1 mm, U = 0.1 m/s, 39 x 39 particles), averaged over t U/l = 7.5 .. 10"
set grid
set title "u along x = l/2"; set xlabel "u / U"; set ylabel "z / l"
set xrange [-0.4:1.05]; set yrange [0:1]; set key bottom right
plot "cavity_u.dat" u 2:1 w l lw 2 t "SPH (linear MLS fit)", \
     "cavity_ghia_u.dat" u 2:1 w p pt 7 ps 1.2 t "Ghia et al. 1982", \
     "" u 3:1 w p pt 6 ps 1.2 t "SPH at Ghia's points"
set title "w along z = l/2"; set xlabel "x / l"; set ylabel "w / U"
set xrange [0:1]; set yrange [-0.35:0.25]; set key bottom left
plot "cavity_w.dat" u 1:2 w l lw 2 t "SPH (linear MLS fit)", \
     "cavity_ghia_w.dat" u 1:2 w p pt 7 ps 1.2 t "Ghia et al. 1982", \
     "" u 1:3 w p pt 6 ps 1.2 t "SPH at Ghia's points"
set title "History"; set xlabel "t U / l"; set ylabel "RMS deviation / U, mean speed / U"
set autoscale x; set yrange [0:*]; set offsets 0, 0, graph 0.55, 0; set key at graph 0.03, 0.97 left top Left reverse font ",9"
set y2label "largest lid density / rho_0"; set y2tics; set ytics nomirror; set autoscale y2
plot "cavity_history.dat" u 1:2 w lp pt 7 ps 0.7 t "RMS vs Ghia (snapshot alone)", \
     "" u 1:3 w lp pt 5 ps 0.7 t "mean fluid speed / U", \
     "" u ($5 == 1 ? $1 : NaN):2 w p pt 6 ps 2 t "averaged", \
     "" u 1:4 axes x1y2 w l dt 2 lw 2 t "lid density (right axis)", \
     0.05 w l lc rgb "black" dt 3 t "tolerance 0.05"
unset multiplot
