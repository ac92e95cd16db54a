# Figures of a tandem-sim run: gnuplot -e "dir='OUT'; title='NAME'" sim/plot_scenario.gp
# path.png: the flange's path (red) with the placed demonstration (blue), 3D;
# timeseries.png: forces (reference, measured, estimated; press direction), alpha_h, psi;
# grey where a human acts on the arm (|f_human| > 1 N: the take-overs).
set datafile separator ","
set terminal pngcairo size 1000,750 noenhanced
set output dir."/path.png"
set title title." : flange path (red) and placed demonstration (blue)"
set xlabel "x (m)"; set ylabel "y (m)"; set zlabel "z (m)"
set view 60, 30
set xyplane relative 0
set key top left
splot dir."/demonstration.csv" using 1:2:3 with lines lw 2 lc rgb "#1f77b4" title "demonstration", \
      dir."/trajectory.csv" using 2:3:4 with lines lw 1.5 lc rgb "#d62728" title "reproduction"

set terminal pngcairo size 1000,900 noenhanced
set output dir."/timeseries.png"
unset title
set multiplot layout 3,1 title title
set xlabel "t (s)"
set y2range [0:1]
unset y2tics
human = dir."/trajectory.csv"
set ylabel "force (N)"
set key top left Left reverse opaque
plot human using 1:($20 > 1 ? 1 : 1/0) axes x1y2 with impulses lc rgb "#e0e0e0" title "human acting", \
     dir."/trajectory.csv" using 1:17 with lines lc rgb "#2ca02c" title "|f_ref|", \
     "" using 1:18 with lines lc rgb "#1f77b4" title "|f_s| (wrist)", \
     "" using 1:19 with lines lc rgb "#d62728" title "|f_est| (joint torques)", \
     "" using 1:20 with lines lc rgb "#7f7f7f" dt 2 title "|f_human|"
set key top right noreverse Right noopaque
set ylabel "alpha_h"
set yrange [-0.05:1.05]
plot human using 1:($20 > 1 ? 1 : 1/0) axes x1y2 with impulses lc rgb "#e0e0e0" notitle, \
     dir."/trajectory.csv" using 1:21 with lines lc rgb "#ff7f0e" title "alpha_h"
set yrange [*:*]
set ylabel "psi (J)"
plot human using 1:($20 > 1 ? 1 : 1/0) axes x1y2 with impulses lc rgb "#e0e0e0" notitle, \
     dir."/trajectory.csv" using 1:22 with lines lc rgb "#9467bd" title "tank energy psi"
unset multiplot
