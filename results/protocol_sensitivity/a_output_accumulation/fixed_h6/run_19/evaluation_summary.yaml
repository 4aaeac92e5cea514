# post-evaluation of results/experiment_a_powered/fixed_h6/run_19/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/fixed_h6/run_19/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.52817857617723, sd: 3.3324384931492235, median: 23.008647430168722, min: 16.00650268943782, max: 31.009615878879693}
preys: {mean: 23.52, sd: 3.3317572031296123, median: 23, min: 16, max: 31}
bootstrap: {mean: 0.008178996177236952, sd: 0.0011787635438633554, median: 0.008319086110645902, min: 0.0005498728407676577, max: 0.00995805753792082}
collision_penalty: {mean: 4.2e-07, sd: 3.2198249528930475e-06, median: 0, min: 0, max: 2.9999999999999997e-05}
collision_steps: {mean: 0.42, sd: 3.2198249528930467, median: 0, min: 0, max: 30}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
