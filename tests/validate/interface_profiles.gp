# interface_profiles.gp -- make validate's plot of the thesis case
# 'interface_profiles' (thesis 3.3.1, Figs. 35-36; spec microsph.md 6): the
# colour, |n|, curvature and surface-tension force |F| of a square drop in
# the first snapshot, along the midline (with the continuum profiles of a
# straight interface, the reference) and along the diagonal (through the
# corners), and the colour and |F| fields (Fig. 35).
# gnuplot -e "out='FILE.png'" interface_profiles.gp (data: profiles_midline.dat,
# profiles_diagonal.dat, profiles_field.dat, profiles_labels.gp)
load "profiles_labels.gp"
set terminal pngcairo size 1500,950
set output out
set multiplot layout 2,3 title "Interface profiles of a square drop (thesis 3.3.1, Figs. 35-36): ".labdrop
set grid
set xlabel "distance from the centre / L (midline: x - x_c; diagonal: signed radius)" font ",10"
set xrange [-0.85:0.85]
set key top left font ",9"
set arrow 1 from 0.5, graph 0 to 0.5, graph 1 nohead dt 2 lc rgb "gray50"
set arrow 2 from -0.5, graph 0 to -0.5, graph 1 nohead dt 2 lc rgb "gray50"
set title "Colour c (edges dashed: midline +-L/2)"; set ylabel "c"; set yrange [-0.05:1.15]
plot "profiles_midline.dat" u 1:2 w p pt 7 ps 0.6 t "midline", \
     "" u 1:7 w l lw 2 lc rgb "red" t "straight interface (continuum)", \
     "profiles_diagonal.dat" u 1:2 w p pt 6 ps 0.6 t "diagonal"
set title "|n| h"; set ylabel "|n| h"; set yrange [-0.02:0.7]
plot "profiles_midline.dat" u 1:3 w p pt 7 ps 0.6 t "midline", \
     "" u 1:8 w l lw 2 lc rgb "red" t "straight interface (continuum)", \
     "profiles_diagonal.dat" u 1:3 w p pt 6 ps 0.6 t "diagonal", \
     0.05 w l dt 3 lc rgb "black" t "flag threshold eps_n"
set title "Curvature k L (interface particles; 0 elsewhere)"; set ylabel "k L"; set autoscale y
plot "profiles_midline.dat" u 1:4 w p pt 7 ps 0.6 t "midline", \
     "profiles_diagonal.dat" u 1:4 w p pt 6 ps 0.6 t "diagonal", \
     0 w l lw 2 lc rgb "red" t "flat side: 0"
set title "|F| = sigma k |n| / (sigma/(L h))"; set ylabel "|F| L h / sigma"
plot "profiles_midline.dat" u 1:5 w p pt 7 ps 0.6 t "midline", \
     "profiles_diagonal.dat" u 1:5 w p pt 6 ps 0.6 t "diagonal", \
     0 w l lw 2 lc rgb "red" t "flat side: 0"
unset arrow 1; unset arrow 2
set size ratio -1
set xrange [-0.85:0.85]; set yrange [-0.85:0.85]
set xlabel "(x - x_c)/L"; set ylabel "(z - z_c)/L"
set palette rgbformulae 33,13,10
set title "Colour field (thesis Fig. 35 left)"; set cbrange [0:1]
plot "profiles_field.dat" u 1:2:3 w p pt 5 ps 0.25 lc palette notitle
set title "|F| L h / sigma (thesis Fig. 35 right)"; set autoscale cb
plot "profiles_field.dat" u 1:2:4 w p pt 5 ps 0.25 lc palette notitle
unset multiplot
