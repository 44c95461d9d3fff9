set terminal pngcairo noenhanced size 1000,600 font 'Sans,10'
set termoption noenhanced
set output 'results/table_4_2_normalised/plots/.sweep.tmp.png'
set datafile separator ','
set grid
set key outside right
set format y '%g'
set title 'Tuned cost per sweep point'
set style data histograms
set style fill solid 0.7
set xlabel 'point'
set ylabel 'J'
set boxwidth 0.8
plot 'results/table_4_2_normalised/table.csv' using 9:xtic(1) title 'J'
