# FED-Alpha: rut depth, predicted against measured (KRC)
# Redraw with: gnuplot fig_rut_vs_measured.gp (in this directory)
set terminal svg size 720,680 dynamic noenhanced font 'sans,13' background 'white'
set output 'fig_rut_vs_measured.svg'
set datafile separator comma
set datafile columnheaders
set title 'FED-Alpha: rut depth, predicted against measured (KRC)'
set xlabel 'measured rut depth [cm] (midpoint, bar: min-max)'
set ylabel 'predicted rut depth [cm]'
set grid lc rgb '#dddddd'
set key inside left top Left reverse box opaque
set xrange [0:18]
set yrange [0:18]
set size ratio -1
plot x with lines dt 2 lw 1.5 lc rgb '#000000' title '1:1 (perfect agreement)', \
     'rut_comparison.csv' using (column("measured_mid_cm")):(strcol("status") eq "ok" ? column("predicted_cm") : NaN):(column("measured_min_cm")):(column("measured_max_cm")):(column("band_min_cm")):(column("band_max_cm")) with xyerrorbars pt 7 ps 1.5 lw 1.5 lc rgb '#0072B2' title 'predicted at 20 % slip (rut_depth_m)', \
     'rut_comparison.csv' using (column("measured_mid_cm")):(strcol("status") eq "ok" ? column("residual_cm") : NaN) with points pt 6 ps 1.5 lw 1.5 lc rgb '#D55E00' title 'after rebound (ze) at 20 % slip', \
     'rut_comparison.csv' using (column("measured_mid_cm")):(strcol("status") eq "ok" ? column("predicted_cm") : NaN):(strcol("label")) with labels left offset 1,-0.8 font 'sans,11' notitle
