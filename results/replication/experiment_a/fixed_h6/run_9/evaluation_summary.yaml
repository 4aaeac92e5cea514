# post-evaluation of results/experiment_a_powered/fixed_h6/run_9/best.txt
config: "runs/replication/replication/experiment_a/fixed_h6/run_9/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.336974358500367, sd: 4.436418591227494, median: 23.008143973636813, min: 3.9949009405873386, max: 30.008926194752274}
preys: {mean: 22.33, sd: 4.4336978660793696, median: 23, min: 4, max: 30}
bootstrap: {mean: 0.006993988500364689, sd: 0.003198459685880156, median: 0.008007651504593899, min: -0.007797618251885222, max: 0.009527500723817233}
collision_penalty: {mean: 1.963e-05, sd: 5.269804492952218e-05, median: 0, min: 0, max: 0.00025499999999999996}
collision_steps: {mean: 19.63, sd: 52.69804492952216, median: 0, min: 0, max: 255}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
