# post-evaluation of results/experiment_a_powered/fixed_h6/run_2/best.txt
config: "runs/replication/replication/experiment_a/fixed_h6/run_2/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.388222425986147, sd: 3.8034910653702405, median: 23.00871694938784, min: 15.000907329017721, max: 34.00972055886855}
preys: {mean: 23.38, sd: 3.8026572314898464, median: 23, min: 15, max: 34}
bootstrap: {mean: 0.008222695986158985, sd: 0.0013789705450496517, median: 0.00854950888275587, min: 0.0009073290177219258, max: 0.01063263335435693}
collision_penalty: {mean: 2.7e-07, sd: 1.6258952467903195e-06, median: 0, min: 0, max: 1.2e-05}
collision_steps: {mean: 0.27, sd: 1.6258952467903205, median: 0, min: 0, max: 12}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
