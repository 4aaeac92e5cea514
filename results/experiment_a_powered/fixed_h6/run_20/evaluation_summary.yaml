# post-evaluation of best.txt
samples: 100
failed: 0
fitness: {mean: 21.557336398673083, sd: 3.846394792340237, median: 22.00831310883268, min: 7.9922913699898634, max: 28.0093913799761}
preys: {mean: 21.55, sd: 3.8438590667781423, median: 22, min: 8, max: 28}
bootstrap: {mean: 0.007360428673087132, sd: 0.0032321203312971453, median: 0.008204867262708596, min: -0.00812697243852205, max: 0.009751084560076983}
collision_penalty: {mean: 2.403e-05, sd: 0.00012906661462245376, median: 0, min: 0, max: 0.000935}
collision_steps: {mean: 24.03, sd: 129.06661462245398, median: 0, min: 0, max: 935}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
