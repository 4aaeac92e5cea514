# post-evaluation of results/experiment_a_powered/genome_h6/run_12/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/genome_h6/run_12/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.008206460634065679, sd: 0.0028396779669688454, median: 0.008496114764310229, min: 0.0009723175726526939, max: 0.013110392024356751}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.008206460634065679, sd: 0.0028396779669688454, median: 0.008496114764310229, min: 0.0009723175726526939, max: 0.013110392024356751}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.96460677692926, sd: 3.124285144735277e-15, median: 2.964606776929263, min: 2.964606776929263, max: 2.964606776929263}
mean_opening_deg: {mean: 24.834560636328924, sd: 3.5706115939831735e-14, median: 24.834560636328888, min: 24.834560636328888, max: 24.834560636328888}
