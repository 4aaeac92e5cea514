# post-evaluation of results/experiment_a_powered/fixed_h6/run_18/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/fixed_h6/run_18/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.61648948350627, sd: 4.854622979480327, median: 23.00859558385707, min: 9.993969039810201, max: 31.009557360945205}
preys: {mean: 22.61, sd: 4.851106298900523, median: 23, min: 10, max: 31}
bootstrap: {mean: 0.006493603506273506, sd: 0.0041631409036437346, median: 0.008193890791204873, min: -0.006749578634550841, max: 0.009747862408849695}
collision_penalty: {mean: 4.1199999999999995e-06, sd: 1.6908117708498623e-05, median: 0, min: 0, max: 0.000127}
collision_steps: {mean: 4.12, sd: 16.90811770849861, median: 0, min: 0, max: 127}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
