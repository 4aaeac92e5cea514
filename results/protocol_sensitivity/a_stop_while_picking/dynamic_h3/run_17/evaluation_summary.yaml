# post-evaluation of results/experiment_a_powered/dynamic_h3/run_17/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/dynamic_h3/run_17/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.00835097547680287, sd: 0.0028881640477053396, median: 0.00875774034362173, min: 0.0010665458986947457, max: 0.013438929227194132}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.00835097547680287, sd: 0.0028881640477053396, median: 0.00875774034362173, min: 0.0010665458986947457, max: 0.013438929227194132}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 1.9333601226991695, sd: 0.2550356482168069, median: 1.9526710236948879, min: 1.1236109161056738, max: 2.4096127154796685}
mean_opening_deg: {mean: 53.43241436056695, sd: 17.952755528962108, median: 54.1648281864651, min: 15.768087734186775, max: 83.91913796446607}
