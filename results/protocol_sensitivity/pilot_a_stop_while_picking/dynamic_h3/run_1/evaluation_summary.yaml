# post-evaluation of runs/replication/pilot_a_stop_while_picking/dynamic_h3/run_1/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_stop_while_picking/dynamic_h3/run_1/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 21.107614584992465, sd: 3.6823105541038554, median: 22.00623736434993, min: 6.993411392341767, max: 29.009709510831662}
preys: {mean: 21.1, sd: 3.680414996363119, median: 22, min: 7, max: 29}
bootstrap: {mean: 0.007614584992466506, sd: 0.0028455001889985676, median: 0.008314611184791789, min: -0.006900573019922377, max: 0.011242715341212144}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.2617008900358413, sd: 0.09609977559630001, median: 2.265444640054535, min: 1.8453986211033306, max: 2.6653837963511604}
mean_opening_deg: {mean: 43.60211035325964, sd: 3.6593297097493216, median: 42.89595501609967, min: 37.69851052660941, max: 62.49147136409724}
