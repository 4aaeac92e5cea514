# post-evaluation of results/experiment_a_powered/dynamic_h3/run_21/best.txt
config: "runs/replication/replication/experiment_a/dynamic_h3/run_21/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 25.707059567957973, sd: 4.819567713860797, median: 26.008388040248775, min: 8.9859642117983, max: 35.00987954660534}
preys: {mean: 25.7, sd: 4.816847537759546, median: 26, min: 9, max: 35}
bootstrap: {mean: 0.007067257957977787, sd: 0.0035052786647856962, median: 0.007958199912569103, min: -0.014035788201699345, max: 0.009879546605340109}
collision_penalty: {mean: 7.689999999999998e-06, sd: 2.0101105552790974e-05, median: 0, min: 0, max: 0.000102}
collision_steps: {mean: 7.69, sd: 20.10110555279099, median: 0, min: 0, max: 102}
mean_range: {mean: 1.4424204971194947, sd: 0.19856153823627168, median: 1.387870716461785, min: 1.1929324740495797, max: 2.4015212366721337}
mean_opening_deg: {mean: 89.80054112594249, sd: 0.021045314557373185, median: 89.80553498628672, min: 89.7391939669209, max: 89.83353864632672}
