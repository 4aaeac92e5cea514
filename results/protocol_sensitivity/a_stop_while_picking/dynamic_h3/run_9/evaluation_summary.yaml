# post-evaluation of results/experiment_a_powered/dynamic_h3/run_9/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/dynamic_h3/run_9/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.008000060167274201, sd: 0.0032123062292166164, median: 0.008502291445868287, min: -0.0017546511563541057, max: 0.013123011907364647}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.008000060167274201, sd: 0.0032123062292166164, median: 0.008502291445868287, min: -0.0017546511563541057, max: 0.013123011907364647}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.881028020454332, sd: 0.2196487501108835, median: 2.9833113527189656, min: 1.881137313912485, max: 2.9992681398091716}
mean_opening_deg: {mean: 44.186441738198326, sd: 27.61873129357961, median: 42.33295967183754, min: 0.6166388216530024, max: 84.61074808371946}
