set terminal pngcairo noenhanced size 1000,600 font 'Sans,10'
set termoption noenhanced
set output 'plots/.rotors.29536.tmp.png'
set datafile separator ','
set grid
set key outside right
set format y '%g'
set title 'Applied rotor speeds'
set xlabel 't (s)'
set ylabel 'w (rad/s)'
plot 'trajectory.csv' skip 1 using 1:18 with lines title 'w1', 'trajectory.csv' skip 1 using 1:19 with lines title 'w2', 'trajectory.csv' skip 1 using 1:20 with lines title 'w3', 'trajectory.csv' skip 1 using 1:21 with lines title 'w4'
