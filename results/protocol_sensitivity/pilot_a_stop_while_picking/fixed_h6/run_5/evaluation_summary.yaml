# post-evaluation of runs/replication/pilot_a_stop_while_picking/fixed_h6/run_5/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_stop_while_picking/fixed_h6/run_5/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 19.668083718231067, sd: 3.154806789125362, median: 20.007968255614458, min: 11.999757378302526, max: 28.00973128375238}
preys: {mean: 19.66, sd: 3.153385226044922, median: 20, min: 12, max: 28}
bootstrap: {mean: 0.008088538231065636, sd: 0.0025339000388194272, median: 0.008561539004129067, min: -0.008006853630673915, max: 0.010095436403181314}
collision_penalty: {mean: 4.8200000000000004e-06, sd: 1.8186119693187712e-05, median: 0, min: 0, max: 0.000121}
collision_steps: {mean: 4.82, sd: 18.186119693187713, median: 0, min: 0, max: 121}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
