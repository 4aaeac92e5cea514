# post-evaluation of best.txt
samples: 100
failed: 0
fitness: {mean: 21.74790965871843, sd: 4.478725686690637, median: 23.007018512123928, min: 6.011354246481017, max: 31.009823408528767}
preys: {mean: 21.74, sd: 4.47804971979201, median: 23, min: 6, max: 31}
bootstrap: {mean: 0.007916638718430567, sd: 0.0018039373627784763, median: 0.008296023844736534, min: 0.000975806922668256, max: 0.011354246481016668}
collision_penalty: {mean: 6.979999999999998e-06, sd: 3.6797557011576214e-05, median: 0, min: 0, max: 0.000346}
collision_steps: {mean: 6.98, sd: 36.79755701157618, median: 0, min: 0, max: 346}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
