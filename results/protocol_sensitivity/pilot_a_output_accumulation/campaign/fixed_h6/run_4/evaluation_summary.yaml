# post-evaluation of best.txt
samples: 100
failed: 0
fitness: {mean: 24.737984595763187, sd: 3.0119018310954884, median: 25.008418015221864, min: 16.006641424180284, max: 31.009216151016766}
preys: {mean: 24.73, sd: 3.0112751082851563, median: 25, min: 16, max: 31}
bootstrap: {mean: 0.007986455763191291, sd: 0.0009852967147253278, median: 0.008094610964393803, min: 0.004099709487489511, max: 0.009374795566485123}
collision_penalty: {mean: 1.86e-06, sd: 5.945917876487994e-06, median: 0, min: 0, max: 2.9e-05}
collision_steps: {mean: 1.86, sd: 5.945917876487989, median: 0, min: 0, max: 29}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
