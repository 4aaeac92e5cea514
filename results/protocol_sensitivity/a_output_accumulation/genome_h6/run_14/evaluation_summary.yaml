# post-evaluation of results/experiment_a_powered/genome_h6/run_14/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/genome_h6/run_14/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 20.205443399576588, sd: 6.193149249369205, median: 21.508970268240816, min: 4.991538545717722, max: 32.00932556661004}
preys: {mean: 20.2, sd: 6.188944199379269, median: 21.5, min: 5, max: 32}
bootstrap: {mean: 0.0054458095765940896, sd: 0.00509964916061269, median: 0.007803987913169017, min: -0.011440468769550766, max: 0.011586790160756713}
collision_penalty: {mean: 2.41e-06, sd: 8.815843176298618e-06, median: 0, min: 0, max: 4.8e-05}
collision_steps: {mean: 2.41, sd: 8.815843176298623, median: 0, min: 0, max: 48}
mean_range: {mean: 2.334715474074962, sd: 4.01693804323107e-15, median: 2.334715474074966, min: 2.334715474074966, max: 2.334715474074966}
mean_opening_deg: {mean: 46.476171649099314, sd: 6.427100869169712e-14, median: 46.47617164909925, min: 46.47617164909925, max: 46.47617164909925}
