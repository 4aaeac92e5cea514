# post-evaluation of results/experiment_a_powered/fixed_h6/run_11/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/fixed_h6/run_11/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 20.92821153008164, sd: 3.5248265442958018, median: 21.008399468532183, min: 9.994947287547584, max: 29.00980749369423}
preys: {mean: 20.92, sd: 3.52388674304067, median: 21, min: 10, max: 29}
bootstrap: {mean: 0.008228550081625733, sd: 0.0016554762798292493, median: 0.00843745208816584, min: -0.005052712452416383, max: 0.009807493694228103}
collision_penalty: {mean: 1.702e-05, sd: 4.516411823292438e-05, median: 0, min: 0, max: 0.00023899999999999998}
collision_steps: {mean: 17.02, sd: 45.16411823292443, median: 0, min: 0, max: 239}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
