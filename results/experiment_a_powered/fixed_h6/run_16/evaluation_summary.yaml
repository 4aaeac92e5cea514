# post-evaluation of best.txt
samples: 100
failed: 0
fitness: {mean: 21.56734376096642, sd: 4.233673083024124, median: 22.008512446046318, min: 5.990122955554697, max: 31.009367885490818}
preys: {mean: 21.56, sd: 4.23148372860567, median: 22, min: 6, max: 31}
bootstrap: {mean: 0.007360430966421477, sd: 0.0030889162832652053, median: 0.008244759436807688, min: -0.010732252290801174, max: 0.009869980596807045}
collision_penalty: {mean: 1.6669999999999998e-05, sd: 4.889982648540819e-05, median: 0, min: 0, max: 0.000289}
collision_steps: {mean: 16.67, sd: 48.89982648540818, median: 0, min: 0, max: 289}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
