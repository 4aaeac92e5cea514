# post-evaluation of best.txt
samples: 100
failed: 0
fitness: {mean: 22.957740148388503, sd: 4.287132390975012, median: 23.008958849588907, min: 7.011278868579081, max: 32.00978949410813}
preys: {mean: 22.95, sd: 4.286165199944133, median: 23, min: 7, max: 32}
bootstrap: {mean: 0.007744518388496999, sd: 0.0022887304869025063, median: 0.008361044121665665, min: -0.0031903535905202013, max: 0.011278868579080698}
collision_penalty: {mean: 4.37e-06, sd: 1.7192701646308834e-05, median: 0, min: 0, max: 0.000117}
collision_steps: {mean: 4.37, sd: 17.192701646308823, median: 0, min: 0, max: 117}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
