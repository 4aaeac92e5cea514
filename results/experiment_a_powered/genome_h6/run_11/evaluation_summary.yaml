# post-evaluation of best.txt
samples: 100
failed: 0
fitness: {mean: 21.726053266055015, sd: 4.533200995508801, median: 22.007514594531873, min: 6.9943655780308855, max: 31.00856819158188}
preys: {mean: 21.72, sd: 4.530658747562952, median: 22, min: 7, max: 31}
bootstrap: {mean: 0.006053466055008395, sd: 0.00321565325304914, median: 0.007071785991152636, min: -0.008655750989886688, max: 0.009194944622079697}
collision_penalty: {mean: 2e-07, sd: 1.9999999999999957e-06, median: 0, min: 0, max: 1.9999999999999998e-05}
collision_steps: {mean: 0.2, sd: 2.0000000000000044, median: 0, min: 0, max: 20}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 19.524192834701307, sd: 2.856489275186539e-14, median: 19.524192834701278, min: 19.524192834701278, max: 19.524192834701278}
