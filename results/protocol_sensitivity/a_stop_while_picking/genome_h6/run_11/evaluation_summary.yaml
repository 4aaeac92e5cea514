# post-evaluation of results/experiment_a_powered/genome_h6/run_11/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/genome_h6/run_11/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.00895751974838362, sd: 0.0032957094992367335, median: 0.009942624053711407, min: -0.0019881354242761123, max: 0.013356932868398242}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.00895751974838362, sd: 0.0032957094992367335, median: 0.009942624053711407, min: -0.0019881354242761123, max: 0.013356932868398242}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 19.524192834701307, sd: 2.856489275186539e-14, median: 19.524192834701278, min: 19.524192834701278, max: 19.524192834701278}
