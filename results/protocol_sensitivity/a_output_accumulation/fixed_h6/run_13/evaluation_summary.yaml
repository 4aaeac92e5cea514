# post-evaluation of results/experiment_a_powered/fixed_h6/run_13/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/fixed_h6/run_13/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 18.676810010158217, sd: 4.90821821695929, median: 19.50719832800724, min: 2.9969433727740946, max: 29.009960767082898}
preys: {mean: 18.67, sd: 4.905274423691011, median: 19.5, min: 3, max: 29}
bootstrap: {mean: 0.0069478401582168505, sd: 0.0033890342153038685, median: 0.008328197547722505, min: -0.008131081800080507, max: 0.010180377018701415}
collision_penalty: {mean: 0.00013783000000000003, sd: 0.0002848953398117712, median: 0, min: 0, max: 0.002056}
collision_steps: {mean: 137.83, sd: 284.89533981177146, median: 0, min: 0, max: 2056}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
