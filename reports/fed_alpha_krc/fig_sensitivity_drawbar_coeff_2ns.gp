# FED-Alpha on 2NS: DP/W by parameterisation
# Redraw with: gnuplot fig_sensitivity_drawbar_coeff_2ns.gp (in this directory)
set terminal svg size 900,600 dynamic noenhanced font 'sans,13' background 'white'
set output 'fig_sensitivity_drawbar_coeff_2ns.svg'
set datafile separator comma
set datafile columnheaders
set title 'FED-Alpha on 2NS: DP/W by parameterisation'
set xlabel 'slip [%]'
set ylabel 'drawbar-pull coefficient DP/W [-]'
set grid lc rgb '#dddddd'
set key outside below center horizontal Left reverse maxcols 2 box opaque
set xrange [0:100]
set bmargin 8
plot 'drawbar_krc_2ns_sand_2018_06_01.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("drawbar_coeff") : NaN) with lines lw 2 dt 1 lc rgb '#0072B2' title 'krc_2ns_sand_2018_06_01', \
     'drawbar_krc_2ns_sand_2018_06_01_no_multipass.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("drawbar_coeff") : NaN) with lines lw 2 dt 2 lc rgb '#0072B2' title 'krc_2ns_sand_2018_06_01 (multi-pass off)', \
     'drawbar_cml_2ns.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("drawbar_coeff") : NaN) with lines lw 2 dt 1 lc rgb '#D55E00' title 'cml_2ns'
