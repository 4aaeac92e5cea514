# post-evaluation of best.txt
samples: 100
failed: 0
fitness: {mean: 24.227097349578056, sd: 4.484812161734558, median: 24.50832577906344, min: 10.9940977173511, max: 33.00913968535651}
preys: {mean: 24.22, sd: 4.482468656056084, median: 24.5, min: 11, max: 33}
bootstrap: {mean: 0.007097999578057616, sd: 0.003152413293264916, median: 0.00817957130157056, min: -0.005902282648900684, max: 0.009839153357246564}
collision_penalty: {mean: 6.499999999999999e-07, sd: 5.9107418051263815e-06, median: 0, min: 0, max: 5.9e-05}
collision_steps: {mean: 0.65, sd: 5.910741805126383, median: 0, min: 0, max: 59}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 36.62729672136938, sd: 3.5706115939831735e-14, median: 36.62729672136935, min: 36.62729672136935, max: 36.62729672136935}
