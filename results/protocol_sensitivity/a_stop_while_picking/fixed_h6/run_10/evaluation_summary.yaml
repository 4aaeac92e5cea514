# post-evaluation of results/experiment_a_powered/fixed_h6/run_10/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/fixed_h6/run_10/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.018165958165776513, sd: 0.0999012857818398, median: 0.008686751525029221, min: -0.003920957624967495, max: 1.0065576780846228}
preys: {mean: 0.01, sd: 0.09999999999999998, median: 0, min: 0, max: 1}
bootstrap: {mean: 0.008165958165776518, sd: 0.0035717513288021072, median: 0.008654708136483651, min: -0.003920957624967495, max: 0.013485428985118765}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
