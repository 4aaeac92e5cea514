# post-evaluation of results/experiment_a_powered/fixed_h6/run_21/best.txt
config: "runs/replication/replication/experiment_a/fixed_h6/run_21/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 19.827159720815953, sd: 4.0180447550110925, median: 20.00724772795025, min: 5.99798307262644, max: 29.007661579366825}
preys: {mean: 19.82, sd: 4.016078795154409, median: 20, min: 6, max: 29}
bootstrap: {mean: 0.007194980815950987, sd: 0.003011563302029549, median: 0.008016204200126706, min: -0.012225965441018175, max: 0.009813791259069529}
collision_penalty: {mean: 3.526e-05, sd: 8.978286039218189e-05, median: 0, min: 0, max: 0.00048199999999999995}
collision_steps: {mean: 35.26, sd: 89.7828603921819, median: 0, min: 0, max: 482}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
