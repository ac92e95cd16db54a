# The tank's account of a tandem-sim run (core controller): gnuplot -e "dir='OUT'; title='NAME'; psi_low=10" sim/plot_tank.gp
# tank.png, top: psi (the paper's Fig. 9 quantity) and the what-if psi had the tank also
# paid the arm's losses to friction and contacts; bottom: energy into the tank by term of
# eq (25), cumulative.
set datafile separator ","
set terminal pngcairo size 1000,800 noenhanced
set output dir."/tank.png"
set multiplot layout 2,1 title title." : energy tank"
set xlabel "t (s)"
set ylabel "psi (J)"
set yrange [0:*]
set key bottom left
plot dir."/tank.csv" using 1:2 with lines lw 2 lc rgb "#9467bd" title "psi (eq 25)", \
     "" using 1:14 with lines lc rgb "#d62728" dt 2 title "what-if: psi - losses to friction and contacts", \
     psi_low with lines lc rgb "#7f7f7f" dt 3 title "psi_low"
set ylabel "energy into the tank (J)"
set yrange [*:*]
set key top left
plot dir."/tank.csv" using 1:3 with lines lc rgb "#1f77b4" title "Dbar damper", \
     "" using 1:5 with lines lc rgb "#aec7e8" lw 2 title "D(t) damper", \
     "" using 1:4 with lines lc rgb "#2ca02c" title "phi w_ref", \
     "" using 1:6 with lines lc rgb "#98df8a" lw 2 title "(1-phi) w_ref", \
     "" using 1:7 with lines lc rgb "#ff7f0e" title "K_w", \
     "" using 1:8 with lines lc rgb "#d62728" lw 2 title "K_i", \
     "" using 1:9 with lines lc rgb "#9467bd" title "K(t) spring", \
     "" using 1:10 with lines lc rgb "#000000" title "limiter", \
     "" using 1:11 with lines lc rgb "#7f7f7f" dt 2 title "psi_high cap"
unset multiplot
