# post-evaluation of results/experiment_a_powered/fixed_h6/run_15/best.txt
config: "runs/replication/replication/experiment_a/fixed_h6/run_15/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.507659514026336, sd: 3.892104714644358, median: 22.506119209057523, min: 13.003463316535221, max: 33.009549363693594}
preys: {mean: 22.5, sd: 3.891197006245526, median: 22.5, min: 13, max: 33}
bootstrap: {mean: 0.0076658640263236166, sd: 0.0018443979630992538, median: 0.008164873054636554, min: -0.0020452323905744483, max: 0.009999729083887085}
collision_penalty: {mean: 6.349999999999999e-06, sd: 2.2229462204448184e-05, median: 0, min: 0, max: 0.00013199999999999998}
collision_steps: {mean: 6.35, sd: 22.229462204448154, median: 0, min: 0, max: 132}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
