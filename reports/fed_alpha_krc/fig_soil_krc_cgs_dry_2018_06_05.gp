# FED-Alpha on krc_cgs_dry_2018_06_05 (CGS dry 5 Jun)
# Redraw with: gnuplot fig_soil_krc_cgs_dry_2018_06_05.gp (in this directory)
set terminal svg size 900,520 dynamic noenhanced font 'sans,13' background 'white'
set output 'fig_soil_krc_cgs_dry_2018_06_05.svg'
set datafile separator comma
set datafile columnheaders
set title 'FED-Alpha on krc_cgs_dry_2018_06_05 (CGS dry 5 Jun)'
set xlabel 'slip [%]'
set ylabel 'coefficient / efficiency [-]'
set grid lc rgb '#dddddd'
set key outside right top box opaque
set xrange [0:100]
plot 'drawbar_krc_cgs_dry_2018_06_05.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("drawbar_coeff") : NaN) with lines lw 2 dt 1 lc rgb '#0072B2' title 'DP/W', \
     'drawbar_krc_cgs_dry_2018_06_05.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("thrust_coeff") : NaN) with lines lw 2 dt 1 lc rgb '#D55E00' title 'F/W', \
     'drawbar_krc_cgs_dry_2018_06_05.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("resistance_coeff") : NaN) with lines lw 2 dt 1 lc rgb '#009E73' title 'R/W', \
     'drawbar_krc_cgs_dry_2018_06_05.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("tractive_efficiency") : NaN) with lines lw 2 dt 1 lc rgb '#CC79A7' title 'eta'
