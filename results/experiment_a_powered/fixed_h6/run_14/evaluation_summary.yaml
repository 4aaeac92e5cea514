# post-evaluation of best.txt
samples: 100
failed: 0
fitness: {mean: 21.71785323379001, sd: 3.3754606551027844, median: 22.007615726381, min: 6.984161125782151, max: 28.009731355013894}
preys: {mean: 21.71, sd: 3.3733806440567853, median: 22, min: 7, max: 28}
bootstrap: {mean: 0.007859903790009459, sd: 0.003091679751070739, median: 0.008456867507622777, min: -0.015838874217848634, max: 0.009920447529855266}
collision_penalty: {mean: 6.67e-06, sd: 4.1752772846890566e-05, median: 0, min: 0, max: 0.00036199999999999996}
collision_steps: {mean: 6.67, sd: 41.75277284689051, median: 0, min: 0, max: 362}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
