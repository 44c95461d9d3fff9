set terminal pngcairo noenhanced size 1000,800 font 'Sans,10'
set termoption noenhanced
set output 'results/compare_optimizers/plots/.convergence.tmp.png'
set datafile separator ','
set grid
set key outside right
set format y '%g'
set multiplot layout 2,1 title 'Median best cost over seeds'
set xlabel 'evaluations'
set ylabel 'median best J'
plot 'results/compare_optimizers/convergence.csv' using 1:2 with steps lw 2 title 'pso', 'results/compare_optimizers/convergence.csv' using 1:3 with steps lw 2 title 'random', 'results/compare_optimizers/convergence.csv' using 1:4 with steps lw 2 title 'nlopt:LN_COBYLA', 'results/compare_optimizers/convergence.csv' using 1:5 with steps lw 2 title 'nlopt:LN_BOBYQA', 'results/compare_optimizers/convergence.csv' using 1:6 with steps lw 2 title 'nlopt:LN_SBPLX', 'results/compare_optimizers/convergence.csv' using 1:7 with steps lw 2 title 'nlopt:GN_DIRECT_L', 'results/compare_optimizers/convergence.csv' using 1:8 with steps lw 2 title 'nlopt:GN_CRS2_LM', 'results/compare_optimizers/convergence.csv' using 1:9 with steps lw 2 title 'ipopt'
set logscale y
set format y '%.0e'
set ylabel 'J - best J (14.2823)'
plot 'results/compare_optimizers/convergence.csv' using 1:(($2) - 14.28234206834392 > 0 ? ($2) - 14.28234206834392 : 1/0) with steps lw 2 title 'pso', 'results/compare_optimizers/convergence.csv' using 1:(($3) - 14.28234206834392 > 0 ? ($3) - 14.28234206834392 : 1/0) with steps lw 2 title 'random', 'results/compare_optimizers/convergence.csv' using 1:(($4) - 14.28234206834392 > 0 ? ($4) - 14.28234206834392 : 1/0) with steps lw 2 title 'nlopt:LN_COBYLA', 'results/compare_optimizers/convergence.csv' using 1:(($5) - 14.28234206834392 > 0 ? ($5) - 14.28234206834392 : 1/0) with steps lw 2 title 'nlopt:LN_BOBYQA', 'results/compare_optimizers/convergence.csv' using 1:(($6) - 14.28234206834392 > 0 ? ($6) - 14.28234206834392 : 1/0) with steps lw 2 title 'nlopt:LN_SBPLX', 'results/compare_optimizers/convergence.csv' using 1:(($7) - 14.28234206834392 > 0 ? ($7) - 14.28234206834392 : 1/0) with steps lw 2 title 'nlopt:GN_DIRECT_L', 'results/compare_optimizers/convergence.csv' using 1:(($8) - 14.28234206834392 > 0 ? ($8) - 14.28234206834392 : 1/0) with steps lw 2 title 'nlopt:GN_CRS2_LM', 'results/compare_optimizers/convergence.csv' using 1:(($9) - 14.28234206834392 > 0 ? ($9) - 14.28234206834392 : 1/0) with steps lw 2 title 'ipopt'
unset logscale y
unset multiplot
