# post-evaluation of results/experiment_a_powered/fixed_h6/run_4/best.txt
config: "runs/replication/replication/experiment_a/fixed_h6/run_4/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 21.31718103148093, sd: 4.215710258892602, median: 22.007990851425447, min: 9.992695317211767, max: 31.008795240968137}
preys: {mean: 21.31, sd: 4.213242710954845, median: 22, min: 10, max: 31}
bootstrap: {mean: 0.007190541480925022, sd: 0.003246065467143659, median: 0.008225705692162438, min: -0.007304682788232818, max: 0.009928115058186106}
collision_penalty: {mean: 9.509999999999999e-06, sd: 3.7091885632817036e-05, median: 0, min: 0, max: 0.000301}
collision_steps: {mean: 9.51, sd: 37.091885632817075, median: 0, min: 0, max: 301}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
