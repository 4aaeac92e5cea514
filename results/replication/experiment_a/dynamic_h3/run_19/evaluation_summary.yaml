# post-evaluation of results/experiment_a_powered/dynamic_h3/run_19/best.txt
config: "runs/replication/replication/experiment_a/dynamic_h3/run_19/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.675868946405796, sd: 5.342569915474474, median: 23.507476263432743, min: 6.99049886784662, max: 33.00890740677215}
preys: {mean: 22.67, sd: 5.3391161830551725, median: 23.5, min: 7, max: 33}
bootstrap: {mean: 0.005889986405791715, sd: 0.0039495725537443994, median: 0.0073153867528792625, min: -0.00966231855605652, max: 0.009263600919741684}
collision_penalty: {mean: 2.104e-05, sd: 6.313220375937422e-05, median: 0, min: 0, max: 0.000363}
collision_steps: {mean: 21.04, sd: 63.1322037593743, median: 0, min: 0, max: 363}
mean_range: {mean: 2.595014076264645, sd: 0.019824587197551126, median: 2.597075596573151, min: 2.5296986516899254, max: 2.6449151217727795}
mean_opening_deg: {mean: 24.734272553300098, sd: 7.179225316038293, median: 22.686182321504063, min: 14.491829286209812, max: 48.66621825230153}
