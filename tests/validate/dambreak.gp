# dambreak.gp -- make validate's plot of the collapse of a water column
# (issue 6; thesis sec. 3.2.2.1, Fig. 31): the front Z = x_front/a against
# T = t sqrt(2g/a) and the residual height H = eta/(2a) at the back wall
# against tau = t sqrt(g/a), msph against Martin and Moyce 1952 (n^2 = 2).
# gnuplot -e "out='FILE.png'" dambreak.gp (data: dambreak_sph.dat,
# dambreak_ref.dat, written by msph-validate dambreak)
set terminal pngcairo size 1100,450
set output out
set multiplot layout 1,2 title "Collapse of a water column (a = 1 m, Case1 geometry): msph against Martin and Moyce 1952, n^2 = 2"
set grid
set key top left Left reverse noopaque
set title "Front"; set xlabel "T = t (2g/a)^{1/2}"; set ylabel "Z = x_{front}/a"
set xrange [0:3.5]; set yrange [0.8:5.6]
plot "dambreak_sph.dat" u 2:3 w l lw 2 t "msph", \
     "dambreak_ref.dat" i 0 u 1:($4 == 1 ? $2 : NaN) w p pt 7 ps 1.2 t "Martin and Moyce (used in the RMS)", \
     "" i 0 u 1:($4 == 0 ? $2 : NaN) w p pt 6 ps 1.2 t "Martin and Moyce (not used)", \
     4 w l dt 2 lc rgb "black" t "right wall (x = 4a)"
set key top right noreverse Right
set title "Residual height at the back wall (informative)"; set xlabel "tau = t (g/a)^{1/2}"
set ylabel "H = eta/(2a)"; set xrange [0:4.5]; set yrange [0:1.05]
plot "dambreak_sph.dat" u 4:5 w l lw 2 t "msph (fluid within 0.1a of the wall)", \
     "dambreak_ref.dat" i 1 u 1:2 w p pt 7 ps 1.2 t "Martin and Moyce"
unset multiplot
