# post-evaluation of best.txt
samples: 100
failed: 0
fitness: {mean: 22.78645294809886, sd: 4.833051291996833, median: 24.0078040045695, min: 9.99209139914003, max: 31.00947538355035}
preys: {mean: 22.78, sd: 4.829580570282317, median: 24, min: 10, max: 31}
bootstrap: {mean: 0.006456918098859166, sd: 0.004043829738632324, median: 0.008099856057517767, min: -0.007908600859969996, max: 0.0098271765496686}
collision_penalty: {mean: 3.97e-06, sd: 1.4314967091414588e-05, median: 0, min: 0, max: 8.999999999999999e-05}
collision_steps: {mean: 3.97, sd: 14.314967091414616, median: 0, min: 0, max: 90}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
