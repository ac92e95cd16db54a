# Instructions per tick on the emulated Cortex-M7, from tandem-replay --count's CSV.
# Usage: gnuplot -e "dir='build/firmware/figures'" firmware/host/plot_tick_cost.gp
if (!exists("dir")) dir = 'build/firmware/figures'
set datafile separator ','
set terminal pngcairo size 1400,500 font ',10'
set output dir.'/tick_cost.png'
set multiplot layout 1,2 title 'Executed instructions per controller tick (button\_press, FR3 dynamics included; target 20,000)'
set xlabel 'time (s)'; set ylabel 'instructions'; set grid
set yrange [0:25000]
plot dir.'/tick_cost.csv' skip 1 using ($1/1000.0):7 with lines lc rgb '#1f77b4' title 'per tick', \
     20000 with lines dt 2 lc rgb '#d62728' title 'target'
set xlabel 'instructions'; set ylabel 'ticks'; set yrange [*:*]
binwidth = 100
set boxwidth binwidth
bin(x) = binwidth * floor(x / binwidth)
plot dir.'/tick_cost.csv' skip 1 using (bin($7)):(1.0) smooth frequency with boxes fill solid 0.5 lc rgb '#1f77b4' title 'histogram'
unset multiplot
