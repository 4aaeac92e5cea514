# post-evaluation of results/experiment_a_powered/genome_h6/run_8/best.txt
config: "runs/replication/replication/experiment_a/genome_h6/run_8/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 20.11426523890542, sd: 7.479822851787443, median: 22.00766601152219, min: 3.9936353119776364, max: 34.00946905962251}
preys: {mean: 20.11, sd: 7.475069676375375, median: 22, min: 4, max: 34}
bootstrap: {mean: 0.004278438905425047, sd: 0.005375754250282396, median: 0.0064873441234158625, min: -0.01727884825742848, max: 0.009623136609347578}
collision_penalty: {mean: 1.32e-05, sd: 3.522998034560215e-05, median: 0, min: 0, max: 0.00018199999999999998}
collision_steps: {mean: 13.2, sd: 35.229980345602186, median: 0, min: 0, max: 182}
mean_range: {mean: 2.046201982190723, sd: 3.124285144735277e-15, median: 2.04620198219072, min: 2.04620198219072, max: 2.04620198219072}
mean_opening_deg: {mean: 60.21271971211692, sd: 5.712978550373078e-14, median: 60.212719712116865, min: 60.212719712116865, max: 60.212719712116865}
