# post-evaluation of results/experiment_a_powered/genome_h6/run_9/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/genome_h6/run_9/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.91679060944171, sd: 4.599611004707832, median: 24.005702656366662, min: 5.989577583698778, max: 32.009559784209124}
preys: {mean: 22.91, sd: 4.597089549185695, median: 24, min: 6, max: 32}
bootstrap: {mean: 0.006815559441702113, sd: 0.003245838430628678, median: 0.007959698621380892, min: -0.010422416301222119, max: 0.009694445047494653}
collision_penalty: {mean: 2.4950000000000003e-05, sd: 7.437950393798413e-05, median: 0, min: 0, max: 0.000484}
collision_steps: {mean: 24.95, sd: 74.37950393798417, median: 0, min: 0, max: 484}
mean_range: {mean: 2.450855026515514, sd: 4.909590941726864e-15, median: 2.450855026515519, min: 2.450855026515519, max: 2.450855026515519}
mean_opening_deg: {mean: 33.57372360906188, sd: 5.712978550373078e-14, median: 33.573723609061936, min: 33.573723609061936, max: 33.573723609061936}
