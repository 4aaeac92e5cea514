# post-evaluation of best.txt
samples: 100
failed: 0
fitness: {mean: 21.707400893969304, sd: 4.120532514542966, median: 22.007973397556263, min: 7.990749980678097, max: 32.009206435782204}
preys: {mean: 21.7, sd: 4.1182030012611035, median: 22, min: 8, max: 32}
bootstrap: {mean: 0.00741115396930772, sd: 0.0032821855965570073, median: 0.008269817885497778, min: -0.011580799917744983, max: 0.01018527052978369}
collision_penalty: {mean: 1.026e-05, sd: 3.524105159003795e-05, median: 0, min: 0, max: 0.000215}
collision_steps: {mean: 10.26, sd: 35.24105159003799, median: 0, min: 0, max: 215}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
