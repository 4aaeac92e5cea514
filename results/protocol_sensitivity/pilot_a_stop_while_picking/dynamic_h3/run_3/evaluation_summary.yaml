# post-evaluation of runs/replication/pilot_a_stop_while_picking/dynamic_h3/run_3/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_stop_while_picking/dynamic_h3/run_3/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.798183832238955, sd: 4.43603253124274, median: 24.008938697824696, min: 7.011211797444856, max: 32.00997579753402}
preys: {mean: 23.79, sd: 4.434244609008986, median: 24, min: 7, max: 32}
bootstrap: {mean: 0.008191332238956938, sd: 0.002665493489003367, median: 0.008702680692371342, min: -0.0057819431637059935, max: 0.011656797444856296}
collision_penalty: {mean: 7.5e-06, sd: 5.158351079423146e-05, median: 0, min: 0, max: 0.000445}
collision_steps: {mean: 7.5, sd: 51.58351079423139, median: 0, min: 0, max: 445}
mean_range: {mean: 1.54717864238619, sd: 0.1719628419539079, median: 1.5264523317871341, min: 1.1006031877229296, max: 2.316457986497511}
mean_opening_deg: {mean: 89.9733212858626, sd: 0.024510624861940927, median: 89.97610772836967, min: 89.76272710176605, max: 89.98933834558358}
