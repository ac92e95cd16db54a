# The paper's Fig. 4 for one LASA shape: each method's field as streamlines (grey, with
# arrows), the demonstrations (red), the encoded demonstration of the VPF (green, dashed)
# and the reproductions from every demonstration's start (black).
# gnuplot -e "dir='...'; shape='...'; xlo=..; xhi=..; ylo=..; yhi=..; t0='..'; ...; t3='..'" plot_fig4.gp
set terminal pngcairo size 1400,1300 font ",12"
set output dir."/fig4.png"
set termoption noenhanced
set multiplot layout 2,2 title shape
set xrange [xlo:xhi]
set yrange [ylo:yhi]
set size ratio -1
unset key
do for [m=0:3] {
  set title (m==0 ? t0 : m==1 ? t1 : m==2 ? t2 : t3)
  k = sprintf("%d", m)
  # the encoded demonstration exists for the VPF panels (2, 3) only
  encoded = (m >= 2) ? dir."/encoded_".k.".dat" : dir."/demonstrations.dat"
  ecolor = (m >= 2) ? "#00a000" : "red"
  edash = (m >= 2) ? 2 : 1
  plot dir."/streamlines_".k.".dat" with lines lc rgb "#b0b0b0" lw 1, \
       dir."/arrows_".k.".dat" with vectors head filled size screen 0.006,20 lc rgb "#808080", \
       dir."/demonstrations.dat" with lines lc rgb "red" lw 1.5, \
       dir."/reproductions_".k.".dat" with lines lc rgb "black" lw 2, \
       encoded with lines lc rgb ecolor dt edash lw 2.5, \
       "+" using (0):(0) every ::0::0 with points pt 7 ps 1.5 lc rgb "black"
}
unset multiplot
