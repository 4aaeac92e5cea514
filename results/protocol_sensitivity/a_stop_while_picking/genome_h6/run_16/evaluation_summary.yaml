# post-evaluation of results/experiment_a_powered/genome_h6/run_16/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/genome_h6/run_16/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.007970715645506766, sd: 0.0034563942367021416, median: 0.008438469160302109, min: -0.0022257953214317697, max: 0.01310172738568941}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.007970715645506766, sd: 0.0034563942367021416, median: 0.008438469160302109, min: -0.0022257953214317697, max: 0.01310172738568941}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.160165137358567, sd: 5.355917390974761e-15, median: 2.1601651373585615, min: 2.1601651373585615, max: 2.1601651373585615}
mean_opening_deg: {mean: 67.35932715651485, sd: 5.712978550373078e-14, median: 67.3593271565148, min: 67.3593271565148, max: 67.3593271565148}
