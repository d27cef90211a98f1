set terminal svg size 800,560 dynamic enhanced font 'Helvetica,13'
set output 'schedule.svg'
$planning << EOD
0 5.610553395445753 1
5.610553395445753 38.91055339544575 2
38.91055339544575 57.81055339544575 3
57.81055339544575 94.71055339544576 4
94.71055339544576 130.71055339544574 5
130.71055339544574 143.31055339544574 6
143.31055339544574 212.7559137619035 7
212.7559137619035 260.7559137619035 8
260.7559137619035 332.7559137619035 9
332.7559137619035 362.7559137619035 10
362.7559137619035 426.3559137619035 11
426.3559137619035 499.55591376190347 12
EOD
$tour << EOD
0 0 0
EOD
$robot << EOD
5.610553395445753 38.91055339544576 1
38.91055339544576 82.45141352974963 2
82.45141352974963 107.16379360597614 3
107.16379360597614 155.41177375479936 4
155.41177375479936 202.48297389999271 5
202.48297389999271 218.9578939508104 6
218.9578939508104 301.34082786338956 7
301.34082786338956 345.88354379563987 8
345.88354379563987 412.6976176940154 9
412.6976176940154 440.5368151516718 10
440.5368151516718 499.5559137619035 11
499.5559137619035 567.4835555585853 12
EOD
$simulated << EOD
3 22 1
23.7 62.7 2
62.7 83.7 3
83.7 124.7 4
124.7 164.7 5
164.7 178.7 6
178.7 251.7 7
251.7 291.7 8
291.7 355.7 9
355.7 382.7 10
382.7 443.7 11
443.7 506.7 12
EOD
set title 'pr1, trial 0 (seed 1): predicted 567.5 s, simulated 506.7 s'
set xlabel 'time (s)'
set ytics ('simulated robot' 1, 'robot (planned)' 2, 'processor' 3)
set yrange [0.3:3.9]
set grid x
set key outside bottom center horizontal
set style textbox opaque noborder
plot $planning using 1:(3):1:2:(3-0.3):(3+0.3) with boxxyerror fs solid 0.6 border lc rgb '#1f77b4' title 'path planning (leg)', $tour using 1:(3):1:2:(3-0.3):(3+0.3) with boxxyerror fs solid 0.6 border lc rgb '#d62728' title 'tour improvement', $robot using 1:(2):1:2:(2-0.3):(2+0.3) with boxxyerror fs solid 0.6 border lc rgb '#2ca02c' title 'travel (planned)', $simulated using 1:(1):1:2:(1-0.3):(1+0.3) with boxxyerror fs solid 0.6 border lc rgb '#ff7f0e' title 'travel (simulated)', $robot using (($1+$2)/2):(2):(sprintf('%d', $3)) with labels notitle, $simulated using (($1+$2)/2):(1):(sprintf('%d', $3)) with labels notitle, $planning using (($1+$2)/2):(3):($2 > $1 ? sprintf('%d', $3) : '') with labels notitle

unset output
