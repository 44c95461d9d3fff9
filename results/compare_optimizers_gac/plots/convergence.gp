set terminal pngcairo noenhanced size 1000,800 font 'Sans,10'
set termoption noenhanced
set output 'results/compare_optimizers_gac/plots/.convergence.tmp.png'
set datafile separator ','
set grid
set key outside right
set format y '%g'
set multiplot layout 2,1 title 'Median best cost over seeds'
set xlabel 'evaluations'
set ylabel 'median best J'
plot 'results/compare_optimizers_gac/convergence.csv' using 1:2 with steps lw 2 title 'pso', 'results/compare_optimizers_gac/convergence.csv' using 1:3 with steps lw 2 title 'random', 'results/compare_optimizers_gac/convergence.csv' using 1:4 with steps lw 2 title 'nlopt:LN_COBYLA', 'results/compare_optimizers_gac/convergence.csv' using 1:5 with steps lw 2 title 'nlopt:GN_ISRES', 'results/compare_optimizers_gac/convergence.csv' using 1:6 with steps lw 2 title 'nlopt:LN_BOBYQA', 'results/compare_optimizers_gac/convergence.csv' using 1:7 with steps lw 2 title 'ipopt'
set logscale y
set format y '%.0e'
set ylabel 'J - best J (9.39371)'
plot 'results/compare_optimizers_gac/convergence.csv' using 1:(($2) - 9.393705887875694 > 0 ? ($2) - 9.393705887875694 : 1/0) with steps lw 2 title 'pso', 'results/compare_optimizers_gac/convergence.csv' using 1:(($3) - 9.393705887875694 > 0 ? ($3) - 9.393705887875694 : 1/0) with steps lw 2 title 'random', 'results/compare_optimizers_gac/convergence.csv' using 1:(($4) - 9.393705887875694 > 0 ? ($4) - 9.393705887875694 : 1/0) with steps lw 2 title 'nlopt:LN_COBYLA', 'results/compare_optimizers_gac/convergence.csv' using 1:(($5) - 9.393705887875694 > 0 ? ($5) - 9.393705887875694 : 1/0) with steps lw 2 title 'nlopt:GN_ISRES', 'results/compare_optimizers_gac/convergence.csv' using 1:(($6) - 9.393705887875694 > 0 ? ($6) - 9.393705887875694 : 1/0) with steps lw 2 title 'nlopt:LN_BOBYQA', 'results/compare_optimizers_gac/convergence.csv' using 1:(($7) - 9.393705887875694 > 0 ? ($7) - 9.393705887875694 : 1/0) with steps lw 2 title 'ipopt'
unset logscale y
unset multiplot
