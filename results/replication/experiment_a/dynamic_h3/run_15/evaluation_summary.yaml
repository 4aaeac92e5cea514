# post-evaluation of results/experiment_a_powered/dynamic_h3/run_15/best.txt
config: "runs/replication/replication/experiment_a/dynamic_h3/run_15/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.97675030007888, sd: 4.085710882295365, median: 24.007753405411343, min: 6.991167194820047, max: 33.00863634228673}
preys: {mean: 23.97, sd: 4.083608525049699, median: 24, min: 7, max: 33}
bootstrap: {mean: 0.006837840078882586, sd: 0.002533761278051918, median: 0.007569731934308324, min: -0.008832805179952464, max: 0.009508343645701647}
collision_penalty: {mean: 8.754000000000003e-05, sd: 0.00017555668571430123, median: 0, min: 0, max: 0.0006259999999999999}
collision_steps: {mean: 87.54, sd: 175.5566857143012, median: 0, min: 0, max: 626}
mean_range: {mean: 2.999678789598406, sd: 9.420656026297796e-05, median: 2.999716683457601, min: 2.999263450429313, max: 2.9997830557805996}
mean_opening_deg: {mean: 34.7241806373408, sd: 4.287492716594546, median: 34.37922381018815, min: 28.09599928433654, max: 66.30283781107715}
