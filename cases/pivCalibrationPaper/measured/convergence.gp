set terminal pngcairo size 1100,450
set output 'convergence.png'
set multiplot layout 1,2
set logscale x
set xlabel 'record length [s]'
set ylabel 'k (T_{DEM2D} = k T_{PIV})'
set key top right
plot 'convergence.dat' u 1:5:6:7 w yerrorbars pt 7 t 'k, 95 % interval (each block)', \
     1.344 w l dt 2 t 'paper 1.344'
set ylabel 'bins within the k fit [%]'
set yrange [0:100]
set key bottom right
plot 'convergence.dat' u 1:10 w p pt 7 t 'within 20 %', '' u 1:9 w p pt 6 t 'within 10 %', \
     96.2 w l dt 2 t 'paper 96.2 %', 79.75 w l dt 3 t 'paper 79.75 %'
unset multiplot
