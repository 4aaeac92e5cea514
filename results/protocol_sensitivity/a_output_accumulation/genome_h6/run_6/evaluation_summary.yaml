# post-evaluation of results/experiment_a_powered/genome_h6/run_6/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/genome_h6/run_6/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.165797067282387, sd: 5.459328634309029, median: 23.007180078587062, min: 3.9939307708797545, max: 31.009160989621055}
preys: {mean: 22.16, sd: 5.456383528686488, median: 23, min: 4, max: 31}
bootstrap: {mean: 0.005798487282391157, sd: 0.0034786573697302417, median: 0.007151130403031151, min: -0.00606922912024558, max: 0.009616447114696275}
collision_penalty: {mean: 1.4199999999999997e-06, sd: 9.996140669419769e-06, median: 0, min: 0, max: 8.7e-05}
collision_steps: {mean: 1.42, sd: 9.996140669419798, median: 0, min: 0, max: 87}
mean_range: {mean: 2.1120389143342773, sd: 1.3389793477436902e-15, median: 2.112038914334276, min: 2.112038914334276, max: 2.112038914334276}
mean_opening_deg: {mean: 47.11659431503361, sd: 7.855345506762982e-14, median: 47.11659431503369, min: 47.11659431503369, max: 47.11659431503369}
