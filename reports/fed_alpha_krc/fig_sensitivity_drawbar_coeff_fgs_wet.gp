# FED-Alpha on FGS wet: DP/W by parameterisation
# Redraw with: gnuplot fig_sensitivity_drawbar_coeff_fgs_wet.gp (in this directory)
set terminal svg size 900,600 dynamic noenhanced font 'sans,13' background 'white'
set output 'fig_sensitivity_drawbar_coeff_fgs_wet.svg'
set datafile separator comma
set datafile columnheaders
set title 'FED-Alpha on FGS wet: DP/W by parameterisation'
set xlabel 'slip [%]'
set ylabel 'drawbar-pull coefficient DP/W [-]'
set grid lc rgb '#dddddd'
set key outside below center horizontal Left reverse maxcols 2 box opaque
set xrange [0:100]
set bmargin 10
plot 'drawbar_krc_fgs_wet_2018_06_05.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("drawbar_coeff") : NaN) with lines lw 2 dt 1 lc rgb '#0072B2' title 'krc_fgs_wet_2018_06_05', \
     'drawbar_krc_fgs_wet_2018_06_29.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("drawbar_coeff") : NaN) with lines lw 2 dt 1 lc rgb '#D55E00' title 'krc_fgs_wet_2018_06_29', \
     'drawbar_krc_fgs_wet_2018_06_05_no_multipass.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("drawbar_coeff") : NaN) with lines lw 2 dt 2 lc rgb '#0072B2' title 'krc_fgs_wet_2018_06_05 (multi-pass off)', \
     'drawbar_krc_fgs_wet_2018_06_29_no_multipass.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("drawbar_coeff") : NaN) with lines lw 2 dt 2 lc rgb '#D55E00' title 'krc_fgs_wet_2018_06_29 (multi-pass off)', \
     'drawbar_cml_fgw.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("drawbar_coeff") : NaN) with lines lw 2 dt 1 lc rgb '#009E73' title 'cml_fgw', \
     'drawbar_au_fgs_wet_1.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("drawbar_coeff") : NaN) with lines lw 2 dt 1 lc rgb '#CC79A7' title 'au_fgs_wet_1', \
     'drawbar_au_fgs_wet_2.csv' using (column("slip")*100):(strcol("status") eq "ok" ? column("drawbar_coeff") : NaN) with lines lw 2 dt 1 lc rgb '#E69F00' title 'au_fgs_wet_2'
