set terminal pngcairo noenhanced size 1000,600 font 'Sans,10'
set termoption noenhanced
set output 'plots/.gac.29536.tmp.png'
set datafile separator ','
set grid
set key outside right
set format y '%g'
set multiplot layout 2,1
set xlabel 't (s)'
set ylabel 'Psi'
set logscale y
plot 'trajectory.csv' skip 1 using 1:26 with lines lw 2 title 'Psi = A B'
unset logscale y
set ylabel 'angle to cone axis (deg)'
plot 'trajectory.csv' skip 1 using 1:(0) with lines title 'no cones'
unset multiplot
