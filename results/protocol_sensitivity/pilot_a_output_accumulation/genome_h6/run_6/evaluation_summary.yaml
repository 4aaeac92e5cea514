# post-evaluation of runs/replication/pilot_a_output_accumulation/genome_h6/run_6/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_output_accumulation/genome_h6/run_6/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 19.764502724835392, sd: 5.982676328067232, median: 21.006979375389164, min: 3.9937494807340066, max: 29.009442144155383}
preys: {mean: 19.76, sd: 5.978277174888933, median: 21, min: 4, max: 29}
bootstrap: {mean: 0.004534774835392888, sd: 0.005043464672184754, median: 0.006394777307750864, min: -0.016585707603225613, max: 0.009525722563289216}
collision_penalty: {mean: 3.2050000000000007e-05, sd: 9.045724197797892e-05, median: 0, min: 0, max: 0.000542}
collision_steps: {mean: 32.05, sd: 90.45724197797894, median: 0, min: 0, max: 542}
mean_range: {mean: 2.2097925685090654, sd: 4.463264492478967e-15, median: 2.209792568509061, min: 2.209792568509061, max: 2.209792568509061}
mean_opening_deg: {mean: 36.811634572361974, sd: 4.998856231576443e-14, median: 36.811634572361925, min: 36.811634572361925, max: 36.811634572361925}
