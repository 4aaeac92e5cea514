# post-evaluation of results/experiment_a_powered/genome_h6/run_20/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/genome_h6/run_20/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 20.01593325300779, sd: 6.813082785155711, median: 22.007756260104163, min: 1.0082402660335987, max: 32.008825909886916}
preys: {mean: 20.01, sd: 6.8098191138705255, median: 22, min: 1, max: 32}
bootstrap: {mean: 0.005933433007784561, sd: 0.004785088218977268, median: 0.00801546243477871, min: -0.008790042940818695, max: 0.011697112796258631}
collision_penalty: {mean: 1.8e-07, sd: 1.799999999999998e-06, median: 0, min: 0, max: 1.8e-05}
collision_steps: {mean: 0.18, sd: 1.7999999999999994, median: 0, min: 0, max: 18}
mean_range: {mean: 2.067043675510774, sd: 0, median: 2.067043675510774, min: 2.067043675510774, max: 2.067043675510774}
mean_opening_deg: {mean: 46.594269722931124, sd: 3.5706115939831735e-14, median: 46.59426972293109, min: 46.59426972293109, max: 46.59426972293109}
