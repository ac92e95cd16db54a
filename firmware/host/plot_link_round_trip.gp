# Round trips host -> image -> host through QEMU's emulated Ethernet (tandem-replay's CSV).
# Usage: gnuplot -e "dir='build/firmware/figures'" firmware/host/plot_link_round_trip.gp
if (!exists("dir")) dir = 'build/firmware/figures'
set datafile separator ','
set terminal pngcairo size 1400,500 font ',10'
set output dir.'/link_round_trip.png'
set multiplot layout 1,2 title 'One measurement out, its command back: UDP over the LAN9118 under QEMU (button\_press, 10 s recorded)'
set xlabel 'exchange'; set ylabel 'round trip (us)'; set grid; set logscale y
plot dir.'/link_round_trip.csv' skip 1 using 1:9 with dots lc rgb '#1f77b4' title 'per exchange', \
     1000 with lines dt 2 lc rgb '#d62728' title '1 ms (1 kHz)'
unset logscale y
set xlabel 'round trip (us)'; set ylabel 'exchanges'; set xrange [0:1500]
binwidth = 10
set boxwidth binwidth
bin(x) = binwidth * floor(x / binwidth)
plot dir.'/link_round_trip.csv' skip 1 using (bin($9)):(1.0) smooth frequency with boxes fill solid 0.5 lc rgb '#1f77b4' title 'histogram'
unset multiplot
