# FED-Alpha on CGS dry: DP/W by parameterisation
# Redraw with: gnuplot fig_sensitivity_drawbar_coeff_cgs_dry.gp (in this directory)
set terminal svg size 900,600 dynamic noenhanced font 'sans,13' background 'white'
set output 'fig_sensitivity_drawbar_coeff_cgs_dry.svg'
set datafile separator comma
set datafile columnheaders
set title 'FED-Alpha on CGS dry: DP/W by parameterisation'
set xlabel 'slip [%]'
set ylabel 'drawbar-pull coefficient DP/W [-]'
set grid lc rgb '#dddddd'
set key outside below center horizontal Left reverse maxcols 2 box opaque
set xrange [0:100]
set bmargin 10
plot 'drawbar_krc_cgs_dry_2018_06_05.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("drawbar_coeff") : NaN) with lines lw 2 dt 1 lc rgb '#0072B2' title 'krc_cgs_dry_2018_06_05', \
     'drawbar_krc_cgs_dry_2018_06_29.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("drawbar_coeff") : NaN) with lines lw 2 dt 1 lc rgb '#D55E00' title 'krc_cgs_dry_2018_06_29', \
     'drawbar_krc_cgs_dry_2018_06_05_no_multipass.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("drawbar_coeff") : NaN) with lines lw 2 dt 2 lc rgb '#0072B2' title 'krc_cgs_dry_2018_06_05 (multi-pass off)', \
     'drawbar_krc_cgs_dry_2018_06_29_no_multipass.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("drawbar_coeff") : NaN) with lines lw 2 dt 2 lc rgb '#D55E00' title 'krc_cgs_dry_2018_06_29 (multi-pass off)', \
     'drawbar_cml_cgd.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("drawbar_coeff") : NaN) with lines lw 2 dt 1 lc rgb '#009E73' title 'cml_cgd', \
     'drawbar_au_cgs_dry_1.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("drawbar_coeff") : NaN) with lines lw 2 dt 1 lc rgb '#CC79A7' title 'au_cgs_dry_1', \
     'drawbar_au_cgs_dry_2.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("drawbar_coeff") : NaN) with lines lw 2 dt 1 lc rgb '#E69F00' title 'au_cgs_dry_2', \
     'drawbar_au_cgs_dry_3.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("drawbar_coeff") : NaN) with lines lw 2 dt 1 lc rgb '#56B4E9' title 'au_cgs_dry_3'
