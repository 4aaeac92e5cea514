# post-evaluation of runs/replication/pilot_a_stop_while_picking/genome_h6/run_1/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_stop_while_picking/genome_h6/run_1/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 15.665059420790087, sd: 6.489242780461582, median: 17.006132820146497, min: 0.9976499818091623, max: 28.008973558558587}
preys: {mean: 15.66, sd: 6.485757512045182, median: 17, min: 1, max: 28}
bootstrap: {mean: 0.005062420790076092, sd: 0.0043067526067373, median: 0.006527094222226859, min: -0.005767640463751498, max: 0.010701601547718851}
collision_penalty: {mean: 3e-06, sd: 1.411282102103323e-05, median: 0, min: 0, max: 0.000108}
collision_steps: {mean: 3, sd: 14.112821021033222, median: 0, min: 0, max: 108}
mean_range: {mean: 1.738219373119759, sd: 2.9011219201113285e-15, median: 1.7382193731197562, min: 1.7382193731197562, max: 1.7382193731197562}
mean_opening_deg: {mean: 37.68542558830316, sd: 3.5706115939831735e-14, median: 37.6854255883032, min: 37.6854255883032, max: 37.6854255883032}
