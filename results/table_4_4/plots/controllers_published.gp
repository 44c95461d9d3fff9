set terminal pngcairo noenhanced size 1000,800 font 'Sans,10'
set termoption noenhanced
set output 'plots/.controllers_published.27048.tmp.png'
set datafile separator ','
set grid
set key outside right
set format y '%g'
set multiplot layout 2,1 title 'Controllers at their published gains'
set xlabel 't (s)'
set ylabel 'z (m)'
plot 'overlay_published.csv' skip 1 using 1:2 with lines lw 2 title 'ROAC', 'overlay_published.csv' skip 1 using 1:4 with lines lw 2 title 'GAC'
set ylabel 'attitude error (deg)'
plot 'overlay_published.csv' skip 1 using 1:3 with lines lw 2 title 'ROAC', 'overlay_published.csv' skip 1 using 1:5 with lines lw 2 title 'GAC'
unset multiplot
