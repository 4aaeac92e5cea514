# post-evaluation of runs/replication/pilot_a_stop_while_picking/genome_h6/run_6/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_stop_while_picking/genome_h6/run_6/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 15.437448678656752, sd: 3.8799515884524527, median: 16.007368434278654, min: 4.000693905477183, max: 22.010277583041514}
preys: {mean: 15.43, sd: 3.877557806848862, median: 16, min: 4, max: 22}
bootstrap: {mean: 0.007451868656749592, sd: 0.0031899592501171557, median: 0.008280013093281673, min: -0.003703308905777184, max: 0.011786463838789056}
collision_penalty: {mean: 3.19e-06, sd: 1.3253316718482356e-05, median: 0, min: 0, max: 8.9e-05}
collision_steps: {mean: 3.19, sd: 13.253316718482363, median: 0, min: 0, max: 89}
mean_range: {mean: 1.7048314871414718, sd: 1.1158161231197417e-15, median: 1.704831487141473, min: 1.704831487141473, max: 1.704831487141473}
mean_opening_deg: {mean: 42.6701798414325, sd: 9.283590144356251e-14, median: 42.67017984143259, min: 42.67017984143259, max: 42.67017984143259}
