# docs/figures/scaling.png from docs/figures/scaling.csv (medians of
# `bash scripts/stress-series.sh scale`): throughput and service memory against fleet size.
#   cd docs/figures && gnuplot ../../scripts/plot-scaling.gp
set terminal pngcairo size 900,420 font ',10'
set output 'scaling.png'
set datafile separator ','
set multiplot layout 1,2 title 'skylink-stress, lock-step, 4 agent processes, 2-core host'
set logscale x
set xlabel 'UAVs'
set grid
set ylabel 'segments/s'
plot 'scaling.csv' every ::1 using 1:2 with linespoints pt 7 title 'throughput'
set ylabel 'service RSS [MiB]'
plot 'scaling.csv' every ::1 using 1:3 with linespoints pt 7 title 'peak', \
     '' every ::1 using 1:4 with linespoints pt 6 title 'idle (radio map included)'
unset multiplot
