set terminal pngcairo noenhanced size 1000,600 font 'Sans,10'
set termoption noenhanced
set output 'results/compare_optimizers/plots/.data_profile.tmp.png'
set datafile separator ','
set grid
set key outside right
set format y '%g'
set title 'Data profile'
set xlabel 'evaluations'
set ylabel 'share of runs at the target'
plot 'results/compare_optimizers/data_profile.csv' using 1:2 with lines lw 2 title 'pso', 'results/compare_optimizers/data_profile.csv' using 1:3 with lines lw 2 title 'random', 'results/compare_optimizers/data_profile.csv' using 1:4 with lines lw 2 title 'nlopt:LN_COBYLA', 'results/compare_optimizers/data_profile.csv' using 1:5 with lines lw 2 title 'nlopt:LN_BOBYQA', 'results/compare_optimizers/data_profile.csv' using 1:6 with lines lw 2 title 'nlopt:LN_SBPLX', 'results/compare_optimizers/data_profile.csv' using 1:7 with lines lw 2 title 'nlopt:GN_DIRECT_L', 'results/compare_optimizers/data_profile.csv' using 1:8 with lines lw 2 title 'nlopt:GN_CRS2_LM', 'results/compare_optimizers/data_profile.csv' using 1:9 with lines lw 2 title 'ipopt'
