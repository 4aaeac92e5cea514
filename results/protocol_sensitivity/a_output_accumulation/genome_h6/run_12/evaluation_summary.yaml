# post-evaluation of results/experiment_a_powered/genome_h6/run_12/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/genome_h6/run_12/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.565681270207104, sd: 5.819953122061965, median: 24.507400767992706, min: 5.985809463027248, max: 36.009821293998975}
preys: {mean: 23.56, sd: 5.815896015632197, median: 24.5, min: 6, max: 36}
bootstrap: {mean: 0.005681270207109703, sd: 0.00474094239403788, median: 0.007553233694582589, min: -0.014190536972752077, max: 0.009821293998972922}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.96460677692926, sd: 3.124285144735277e-15, median: 2.964606776929263, min: 2.964606776929263, max: 2.964606776929263}
mean_opening_deg: {mean: 24.834560636328924, sd: 3.5706115939831735e-14, median: 24.834560636328888, min: 24.834560636328888, max: 24.834560636328888}
