# post-evaluation of results/experiment_a_powered/dynamic_h3/run_15/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/dynamic_h3/run_15/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.74605594482521, sd: 4.482713624592062, median: 23.006075286848215, min: 8.99476339269003, max: 33.00941793635316}
preys: {mean: 22.74, sd: 4.480304823684579, median: 23, min: 9, max: 33}
bootstrap: {mean: 0.006151274825200837, sd: 0.0027882382761590897, median: 0.006941948547967459, min: -0.0052366073099686045, max: 0.009432989815778132}
collision_penalty: {mean: 9.533e-05, sd: 0.0002389250360014262, median: 0, min: 0, max: 0.001847}
collision_steps: {mean: 95.33, sd: 238.92503600142615, median: 0, min: 0, max: 1847}
mean_range: {mean: 2.9998680025146474, sd: 4.083576351786437e-05, median: 2.9998812520487332, min: 2.9996418090440984, max: 2.9999149329299075}
mean_opening_deg: {mean: 46.24795719900795, sd: 5.56883705293761, median: 45.140907765175285, min: 37.312786076497225, max: 68.75858636151538}
