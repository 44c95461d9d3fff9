set terminal pngcairo noenhanced size 1000,600 font 'Sans,10'
set termoption noenhanced
set output 'plots/.responses.29536.tmp.png'
set datafile separator ','
set grid
set key outside right
set format y '%g'
set multiplot layout 2,2 title 'Responses against references'
set xlabel 't (s)'
set ylabel 'z (m)'
plot 'trajectory.csv' skip 1 using 1:($4) with lines lw 2 title 'z', 'trajectory.csv' skip 1 using 1:($22) with lines dt 2 lw 2 title 'reference'
set ylabel 'phi (deg)'
plot 'trajectory.csv' skip 1 using 1:($8*180/pi) with lines lw 2 title 'phi', 'trajectory.csv' skip 1 using 1:($23*180/pi) with lines dt 2 lw 2 title 'reference'
set ylabel 'theta (deg)'
plot 'trajectory.csv' skip 1 using 1:($9*180/pi) with lines lw 2 title 'theta', 'trajectory.csv' skip 1 using 1:($24*180/pi) with lines dt 2 lw 2 title 'reference'
set ylabel 'psi (deg)'
plot 'trajectory.csv' skip 1 using 1:($10*180/pi) with lines lw 2 title 'psi', 'trajectory.csv' skip 1 using 1:($25*180/pi) with lines dt 2 lw 2 title 'reference'
unset multiplot
