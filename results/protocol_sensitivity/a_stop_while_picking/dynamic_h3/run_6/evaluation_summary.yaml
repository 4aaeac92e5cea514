# post-evaluation of results/experiment_a_powered/dynamic_h3/run_6/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/dynamic_h3/run_6/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.00784725096821263, sd: 0.0034671226506373678, median: 0.00803033703505509, min: -0.0018373452898621818, max: 0.013384352992787386}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.00784725096821263, sd: 0.0034671226506373678, median: 0.00803033703505509, min: -0.0018373452898621818, max: 0.013384352992787386}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 1.8814074302115011, sd: 0.5960854533796472, median: 2.0472300494172817, min: 0.2926981160578439, max: 2.583837597065232}
mean_opening_deg: {mean: 89.97475900950714, sd: 0.035979633087831205, median: 89.99448197088094, min: 89.85939581008103, max: 89.99994126857013}
