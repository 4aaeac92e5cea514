# post-evaluation of results/experiment_a_powered/dynamic_h3/run_8/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/dynamic_h3/run_8/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.00736548978137854, sd: 0.0032300186817010123, median: 0.007530096704690036, min: -0.0007304385053168283, max: 0.013234107985098874}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.00736548978137854, sd: 0.0032300186817010123, median: 0.007530096704690036, min: -0.0007304385053168283, max: 0.013234107985098874}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.99999737613897, sd: 7.642132199568671e-07, median: 2.99999745825569, min: 2.9999956576522404, max: 2.9999983175619622}
mean_opening_deg: {mean: 88.9227000327698, sd: 1.3233595686497917, median: 89.9000432155276, min: 86.32616216638371, max: 89.99704275106292}
