# Draws the closed-loop demonstration's figures from its CSV files.
# Usage: gnuplot -e "dir='build/demo'" sim/plot_closed_loop_demo.gp
if (!exists("dir")) dir = 'build/demo'
set datafile separator ','
set terminal pngcairo size 1400,600 font ',10'

set output dir.'/field.png'
set multiplot layout 1,2 title 'Reference field (eqs 13-14, alpha_h = 0) on a horizontal slice, and the closed-loop path'
set xlabel 'x (m)'; set ylabel 'y (m)'; set size ratio -1; set key bottom right
scale = 0.08
plot dir.'/field.csv' skip 1 using 1:2:($4*scale):($5*scale) with vectors head size 0.004,20 lc rgb '#999999' title 'xdot_{ref}', \
     dir.'/demonstration_placed.csv' skip 1 using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'demonstration (placed)', \
     dir.'/path.csv' skip 1 using 2:3 with lines lw 2 lc rgb '#d62728' title 'robot path'
set xlabel 'x (m)'; set ylabel 'z (m)'
plot dir.'/demonstration_placed.csv' skip 1 using 1:3 with lines lw 2 lc rgb '#1f77b4' title 'demonstration (placed)', \
     dir.'/path.csv' skip 1 using 2:4 with lines lw 2 lc rgb '#d62728' title 'robot path'
unset multiplot

set output dir.'/timeseries.png'
set size noratio
set multiplot layout 3,1 title 'Authority, tank energy and force along the closed loop'
set xlabel ''; set key top right
set ylabel 'alpha_h'; set yrange [-0.05:1.05]
plot dir.'/path.csv' skip 1 using 1:11 with lines lw 2 lc rgb '#ff7f0e' title 'alpha_h'
set yrange [*:*]; set ylabel 'psi (J)'
plot dir.'/path.csv' skip 1 using 1:12 with lines lw 2 lc rgb '#2ca02c' title 'tank energy'
set xlabel 't (s)'; set ylabel 'f_z (N)'
plot dir.'/path.csv' skip 1 using 1:(-$13) with lines lw 2 lc rgb '#2ca02c' title '-f_{z,ref}', \
     dir.'/path.csv' skip 1 using 1:(-$14) with lines lw 2 lc rgb '#1f77b4' title '-f_{z,s} (measured)'
unset multiplot
