# post-evaluation of results/experiment_a_powered/fixed_h6/run_14/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/fixed_h6/run_14/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.007510607740436, sd: 4.014831981515331, median: 23.007880062354985, min: 4.988558131250891, max: 31.008438513492763}
preys: {mean: 22, sd: 4.012606397469119, median: 23, min: 5, max: 31}
bootstrap: {mean: 0.007519877740437921, sd: 0.0031150879880586313, median: 0.008370238192681241, min: -0.011441868749109019, max: 0.009915407172383029}
collision_penalty: {mean: 9.27e-06, sd: 3.2792538877930865e-05, median: 0, min: 0, max: 0.00017099999999999998}
collision_steps: {mean: 9.27, sd: 32.792538877930845, median: 0, min: 0, max: 171}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
