# FED-Alpha: tractive efficiency eta [-] against slip
# Redraw with: gnuplot fig_tractive_efficiency.gp (in this directory)
set terminal svg size 900,520 dynamic noenhanced font 'sans,13' background 'white'
set output 'fig_tractive_efficiency.svg'
set datafile separator comma
set datafile columnheaders
set title 'FED-Alpha: tractive efficiency eta [-] against slip'
set xlabel 'slip [%]'
set ylabel 'tractive efficiency eta [-]'
set grid lc rgb '#dddddd'
set key outside right top box opaque
set xrange [0:100]
plot 'drawbar_krc_fgs_dry_2018_06_05.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("tractive_efficiency") : NaN) with lines lw 2 dt 1 lc rgb '#0072B2' title 'FGS dry 5 Jun', \
     'drawbar_krc_fgs_wet_2018_06_05.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("tractive_efficiency") : NaN) with lines lw 2 dt 1 lc rgb '#D55E00' title 'FGS wet 5 Jun', \
     'drawbar_krc_cgs_dry_2018_06_05.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("tractive_efficiency") : NaN) with lines lw 2 dt 1 lc rgb '#009E73' title 'CGS dry 5 Jun', \
     'drawbar_krc_2ns_sand_2018_06_01.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("tractive_efficiency") : NaN) with lines lw 2 dt 1 lc rgb '#CC79A7' title '2NS 1 Jun', \
     'drawbar_krc_fgs_dry_2018_06_29.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("tractive_efficiency") : NaN) with lines lw 2 dt 2 lc rgb '#0072B2' title 'FGS dry 29 Jun', \
     'drawbar_krc_fgs_wet_2018_06_29.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("tractive_efficiency") : NaN) with lines lw 2 dt 2 lc rgb '#D55E00' title 'FGS wet 29 Jun', \
     'drawbar_krc_cgs_dry_2018_06_29.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("tractive_efficiency") : NaN) with lines lw 2 dt 2 lc rgb '#009E73' title 'CGS dry 29 Jun'
