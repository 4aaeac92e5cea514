# post-evaluation of results/experiment_a_powered/dynamic_h3/run_4/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/dynamic_h3/run_4/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 26.077213605906778, sd: 4.189841594768203, median: 26.00830268575516, min: 12.996543635978608, max: 37.00931705841618}
preys: {mean: 26.07, sd: 4.1881386140510015, median: 26, min: 13, max: 37}
bootstrap: {mean: 0.007223145906778611, sd: 0.0022690560250903102, median: 0.007831360450562153, min: -0.005802964642396464, max: 0.00939563852896018}
collision_penalty: {mean: 9.539999999999998e-06, sd: 2.799546139262323e-05, median: 0, min: 0, max: 0.000145}
collision_steps: {mean: 9.54, sd: 27.99546139262324, median: 0, min: 0, max: 145}
mean_range: {mean: 2.3042173444005907, sd: 0.1577609456405237, median: 2.315712620664611, min: 1.7534272798495982, max: 2.7495238302930027}
mean_opening_deg: {mean: 82.53462982431705, sd: 1.0780994631688832, median: 82.65242252685576, min: 77.06622564181325, max: 84.78537234008134}
