# post-evaluation of runs/replication/pilot_a_output_accumulation/fixed_h6/run_1/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_output_accumulation/fixed_h6/run_1/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 21.426680894270447, sd: 5.329846684949427, median: 23.006716178151976, min: 3.9892820825623, max: 29.009080890831928}
preys: {mean: 21.42, sd: 5.326093571021142, median: 23, min: 4, max: 29}
bootstrap: {mean: 0.0067093942704441085, sd: 0.004436849543603613, median: 0.008324085611514338, min: -0.013684723149027805, max: 0.010183669361544502}
collision_penalty: {mean: 2.8500000000000005e-05, sd: 9.999297955154638e-05, median: 0, min: 0, max: 0.000799}
collision_steps: {mean: 28.5, sd: 99.99297955154631, median: 0, min: 0, max: 799}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
