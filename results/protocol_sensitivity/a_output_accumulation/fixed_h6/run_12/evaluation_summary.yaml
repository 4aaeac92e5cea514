# post-evaluation of results/experiment_a_powered/fixed_h6/run_12/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/fixed_h6/run_12/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.277611252858065, sd: 4.305757388248621, median: 24.00782341598697, min: 8.991844417744767, max: 36.00937441624291}
preys: {mean: 23.27, sd: 4.303756874211556, median: 24, min: 9, max: 36}
bootstrap: {mean: 0.0076203228580589396, sd: 0.0027587654115141776, median: 0.008352993147052068, min: -0.008155582255232687, max: 0.009988193675772555}
collision_penalty: {mean: 9.07e-06, sd: 3.896962168332424e-05, median: 0, min: 0, max: 0.000317}
collision_steps: {mean: 9.07, sd: 38.96962168332426, median: 0, min: 0, max: 317}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
