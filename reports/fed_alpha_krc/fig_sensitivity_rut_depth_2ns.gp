# FED-Alpha on 2NS: rut depth by parameterisation
# Redraw with: gnuplot fig_sensitivity_rut_depth_2ns.gp (in this directory)
set terminal svg size 900,600 dynamic noenhanced font 'sans,13' background 'white'
set output 'fig_sensitivity_rut_depth_2ns.svg'
set datafile separator comma
set datafile columnheaders
set title 'FED-Alpha on 2NS: rut depth by parameterisation'
set xlabel 'slip [%]'
set ylabel 'rut depth (deepest sinkage, last axle) [cm]'
set grid lc rgb '#dddddd'
set key outside below center horizontal Left reverse maxcols 2 box opaque
set xrange [0:100]
set yrange [0:*]
set bmargin 8
plot 'drawbar_krc_2ns_sand_2018_06_01.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("rut_depth_m")*100 : NaN) with lines lw 2 dt 1 lc rgb '#0072B2' title 'krc_2ns_sand_2018_06_01', \
     'drawbar_krc_2ns_sand_2018_06_01_no_multipass.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("rut_depth_m")*100 : NaN) with lines lw 2 dt 2 lc rgb '#0072B2' title 'krc_2ns_sand_2018_06_01 (multi-pass off)', \
     'drawbar_cml_2ns.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("rut_depth_m")*100 : NaN) with lines lw 2 dt 1 lc rgb '#D55E00' title 'cml_2ns'
