# post-evaluation of best.txt
samples: 100
failed: 0
fitness: {mean: 23.288160398731794, sd: 2.767735210622017, median: 23.00837485524735, min: 16.00805973868285, max: 31.00971967820901}
preys: {mean: 23.28, sd: 2.7673420132289066, median: 23, min: 16, max: 31}
bootstrap: {mean: 0.008160728731788186, sd: 0.0009629110589275311, median: 0.00828498114280188, min: 0.005353629715803977, max: 0.009831603920916079}
collision_penalty: {mean: 3.2999999999999996e-07, sd: 1.694047809183077e-06, median: 0, min: 0, max: 1.1e-05}
collision_steps: {mean: 0.33, sd: 1.6940478091830764, median: 0, min: 0, max: 11}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
