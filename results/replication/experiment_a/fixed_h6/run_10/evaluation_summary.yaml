# post-evaluation of results/experiment_a_powered/fixed_h6/run_10/best.txt
config: "runs/replication/replication/experiment_a/fixed_h6/run_10/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 20.55791175978309, sd: 3.751208928365458, median: 20.00834067534607, min: 10.01002059191103, max: 35.00985561507819}
preys: {mean: 20.55, sd: 3.750757499250227, median: 20, min: 10, max: 35}
bootstrap: {mean: 0.007913069783082132, sd: 0.001318732093054734, median: 0.00826465692899201, min: 0.0032977650940301216, max: 0.010020591911030143}
collision_penalty: {mean: 1.31e-06, sd: 4.215639472442606e-06, median: 0, min: 0, max: 1.8999999999999998e-05}
collision_steps: {mean: 1.31, sd: 4.215639472442607, median: 0, min: 0, max: 19}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
