# post-evaluation of results/experiment_a_powered/genome_h6/run_6/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/genome_h6/run_6/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.00784725096821263, sd: 0.0034671226506373678, median: 0.00803033703505509, min: -0.0018373452898621818, max: 0.013384352992787386}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.00784725096821263, sd: 0.0034671226506373678, median: 0.00803033703505509, min: -0.0018373452898621818, max: 0.013384352992787386}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.1120389143342773, sd: 1.3389793477436902e-15, median: 2.112038914334276, min: 2.112038914334276, max: 2.112038914334276}
mean_opening_deg: {mean: 47.11659431503361, sd: 7.855345506762982e-14, median: 47.11659431503369, min: 47.11659431503369, max: 47.11659431503369}
