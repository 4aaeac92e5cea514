# post-evaluation of results/experiment_a_powered/genome_h6/run_12/best.txt
config: "runs/replication/replication/experiment_a/genome_h6/run_12/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.865253037370323, sd: 5.805872765407853, median: 24.007840508682378, min: 5.986559573681511, max: 38.00921147512487}
preys: {mean: 22.86, sd: 5.801462720467117, median: 24, min: 6, max: 38}
bootstrap: {mean: 0.005253037370313083, sd: 0.0053274953549478365, median: 0.007470261659100034, min: -0.01344042631848903, max: 0.009813435320604908}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.96460677692926, sd: 3.124285144735277e-15, median: 2.964606776929263, min: 2.964606776929263, max: 2.964606776929263}
mean_opening_deg: {mean: 24.834560636328924, sd: 3.5706115939831735e-14, median: 24.834560636328888, min: 24.834560636328888, max: 24.834560636328888}
