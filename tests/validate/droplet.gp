# droplet.gp -- make validate's plot of the thesis case 'droplet' (square
# drop oscillation, thesis 3.3.2, Figs. 38-39; spec microsph.md 6): the
# diameter max x - min x of the drop against time for each resolution
# (Fig. 39), the final diameters against the spacing, and the drop's
# particles of the finest run at t = 0, 0.2, 0.6, 1.4 s (Fig. 38) with
# the disc of the same area (the reference, D = 2L/sqrt(pi)).
# gnuplot -e "out='FILE.png'" droplet.gp (data: droplet_N.dat,
# droplet_final.dat, droplet_shapes.dat, droplet_labels.gp from msph-validate)
load "droplet_labels.gp"
thesis = 1.139
set terminal pngcairo size 1500,950
set output out
set multiplot layout 2,3 title "Square drop oscillation (thesis 3.3.2): reference D = 2L/sqrt(pi) = 1.128 L, thesis about 1.139 L"
set grid
set key bottom right
set title "Diameter max x - min x of the drop (thesis Fig. 39)"
set xlabel "t (s)"; set ylabel "D / L"
plot for [i=1:nrun] sprintf("droplet_%d.dat", i) u 1:2 w l lw 2 t value(sprintf("lab%d", i)), \
     sprintf("droplet_%d.dat", nrun) u 1:4 w l dt 2 lc rgb "black" t "area-equivalent (finest)", \
     dref w l lw 2 lc rgb "red" t "2L/sqrt(pi)", thesis w l dt 3 lw 2 lc rgb "gray40" t "thesis final 1.139"
set title "Final diameter (mean over the last tenth of the run)"
set xlabel "dx / L"; set ylabel "D / L"; set xrange [0:0.06]; set yrange [0.98:1.15]; set key bottom left font ",10"
plot "droplet_final.dat" u 1:2 w lp pt 7 ps 1.2 lw 2 t "max x - min x (thesis' measure)", \
     "" u 1:3 w p pt 6 ps 2 t "max z - min z", \
     "" u 1:5 w lp pt 5 ps 1 t "max x - min x + dx", \
     "" u 1:4 w lp pt 9 ps 1.2 t "area-equivalent", \
     dref w l lw 2 lc rgb "red" t "2L/sqrt(pi)", dref*0.97 w l dt 2 lc rgb "red" t "-3 % (tolerance)", \
     thesis w l dt 3 lw 2 lc rgb "gray40" t "thesis 1.139"
unset xrange; unset yrange
set size ratio -1
set xrange [-0.75:0.75]; set yrange [-0.75:0.75]
set xlabel "(x - x_c)/L"; set ylabel "(z - z_c)/L"
set parametric; set trange [0:2*pi]
set key top right
do for [k=0:3] {
  set title sprintf("Drop particles of the finest run, t = %.3g s", value(sprintf("tshape%d", k)))
  plot "droplet_shapes.dat" index k u 1:2 w p pt 7 ps 0.3 lc rgb "blue" t "drop", \
       dref/2*cos(t), dref/2*sin(t) w l lw 2 lc rgb "red" t "disc of equal area"
}
unset parametric
unset multiplot
