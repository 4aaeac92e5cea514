# post-evaluation of runs/replication/pilot_a_stop_while_picking/fixed_h6/run_6/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_stop_while_picking/fixed_h6/run_6/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 18.97754516578323, sd: 4.695697908320058, median: 20.009203332200503, min: 0.014961356337091218, max: 26.010257067516147}
preys: {mean: 18.97, sd: 4.69354811836354, median: 20, min: 0, max: 26}
bootstrap: {mean: 0.007788105783229435, sd: 0.003458202352974704, median: 0.008800191773250008, min: -0.013474991451053613, max: 0.014961356337091218}
collision_penalty: {mean: 0.00024293999999999992, sd: 0.00044284116723035063, median: 0, min: 0, max: 0.001992}
collision_steps: {mean: 242.94, sd: 442.84116723035083, median: 0, min: 0, max: 1992}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
