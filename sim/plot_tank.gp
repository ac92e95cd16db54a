# The tank's account of a tandem-sim run (core controller): gnuplot -e "dir='OUT'; title='NAME'; psi_low=10" sim/plot_tank.gp
# tank.png, top: psi against time with psi_low (the paper's Fig. 9); bottom: the energy into
# the tank by term of the core's account (tank_flows.hpp), cumulative, beside minus the arm's
# losses to joint friction and the tool's contacts (on the physical port the tank pays them).
set datafile separator ","
set terminal pngcairo size 1200,800 noenhanced
set output dir."/tank.png"
set multiplot layout 2,1 title title." : energy tank"
set xlabel "t (s)"
set ylabel "psi (J)"
set yrange [0:*]
set key bottom left
plot dir."/tank.csv" using 1:2 with lines lw 2 lc rgb "#9467bd" title "psi", \
     psi_low with lines lc rgb "#7f7f7f" dt 3 title "psi_low"
set ylabel "energy into the tank (J)"
set yrange [*:*]
set key outside right top
plot dir."/tank.csv" using 1:3 with lines lc rgb "#1f77b4" title "dissipation (Dbar)", \
     "" using 1:4 with lines lc rgb "#2ca02c" title "phi w_ref", \
     "" using 1:5 with lines lc rgb "#17becf" title "feed-forward", \
     "" using 1:6 with lines lc rgb "#bcbd22" title "moving reference (Kbar, Dbar)", \
     "" using 1:7 with lines lc rgb "#9467bd" title "K(t) spring", \
     "" using 1:8 with lines lc rgb "#aec7e8" lw 2 title "D(t) damper", \
     "" using 1:9 with lines lc rgb "#98df8a" lw 2 title "(1-phi) w_ref", \
     "" using 1:10 with lines lc rgb "#ff7f0e" title "K_w", \
     "" using 1:11 with lines lc rgb "#d62728" lw 2 title "K_i", \
     "" using 1:12 with lines lc rgb "#8c564b" title "null space", \
     "" using 1:13 with lines lc rgb "#000000" title "limiter", \
     "" using 1:($3+$4+$5+$6+$7+$8+$9+$10+$11+$12+$13+$14+$15) with lines lw 2 lc rgb "#000000" dt 2 title "sum", \
     "" using 1:(-$16-$17) with lines lw 2 lc rgb "#e377c2" dt 3 title "-(joint friction + tool contacts)"
unset multiplot
