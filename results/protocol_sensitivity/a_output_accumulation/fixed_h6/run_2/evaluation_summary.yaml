# post-evaluation of results/experiment_a_powered/fixed_h6/run_2/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/fixed_h6/run_2/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.517842579202462, sd: 3.639674625875344, median: 22.008800811596842, min: 15.00809302263667, max: 35.00940291374272}
preys: {mean: 22.51, sd: 3.639000306722059, median: 22, min: 15, max: 35}
bootstrap: {mean: 0.0078434592024655, sd: 0.0013071121489370593, median: 0.008152658560687285, min: 0.0034271140692706545, max: 0.009744818559595}
collision_penalty: {mean: 8.799999999999999e-07, sd: 2.771718644167234e-06, median: 0, min: 0, max: 1.3e-05}
collision_steps: {mean: 0.88, sd: 2.7717186441672346, median: 0, min: 0, max: 13}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
