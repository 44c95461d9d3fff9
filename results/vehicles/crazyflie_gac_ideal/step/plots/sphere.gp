set terminal pngcairo noenhanced size 1000,600 font 'Sans,10'
set termoption noenhanced
set output 'plots/.sphere.29587.tmp.png'
set datafile separator ','
set grid
set key outside right
set format y '%g'
set title 'Sensor direction R r on the unit sphere'
set view equal xyz
set xrange [-1:1]
set yrange [-1:1]
set zrange [-1:1]
set parametric
set isosamples 18,12
set urange [0:2*pi]
set vrange [-pi/2:pi/2]
splot cos(u)*cos(v),sin(u)*cos(v),sin(v) with lines lc rgb '#dddddd' title '', 'trajectory.csv' skip 1 using 38:39:40 with lines lw 3 lc rgb 'red' title 'sensor path'
