# post-evaluation of results/experiment_a_powered/dynamic_h3/run_11/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/dynamic_h3/run_11/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.00895751974838362, sd: 0.0032957094992367335, median: 0.009942624053711407, min: -0.0019881354242761123, max: 0.013356932868398242}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.00895751974838362, sd: 0.0032957094992367335, median: 0.009942624053711407, min: -0.0019881354242761123, max: 0.013356932868398242}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.633054757222514, sd: 0.5785601520194439, median: 2.9094639594043703, min: 0.6772538099367964, max: 2.993608490063284}
mean_opening_deg: {mean: 10.832859753658965, sd: 2.0661055221508033, median: 11.9484255961362, min: 2.784208629690614, max: 12.896362807538823}
