# post-evaluation of results/experiment_a_powered/dynamic_h3/run_5/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/dynamic_h3/run_5/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.42674275585057, sd: 4.1055277251846025, median: 23.007719422879056, min: 7.991874331007598, max: 31.009358458449757}
preys: {mean: 22.42, sd: 4.102672201373051, median: 23, min: 8, max: 31}
bootstrap: {mean: 0.006774715850563805, sd: 0.003563919129549909, median: 0.007964823619249495, min: -0.011304028247293263, max: 0.009549211295080693}
collision_penalty: {mean: 3.196e-05, sd: 6.210270411653471e-05, median: 0, min: 0, max: 0.00033299999999999996}
collision_steps: {mean: 31.96, sd: 62.102704116534774, median: 0, min: 0, max: 333}
mean_range: {mean: 2.737683537690621, sd: 0.04482702740884672, median: 2.73074831250358, min: 2.647276419698072, max: 2.891185658909804}
mean_opening_deg: {mean: 45.80395476649853, sd: 6.739691584779856, median: 44.640069256505626, min: 32.74932033727028, max: 70.54328655770995}
