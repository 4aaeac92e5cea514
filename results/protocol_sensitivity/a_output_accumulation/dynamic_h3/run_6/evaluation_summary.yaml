# post-evaluation of results/experiment_a_powered/dynamic_h3/run_6/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/dynamic_h3/run_6/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 19.317912303965908, sd: 4.067118049803225, median: 20.006671759863302, min: 0.011514194369805195, max: 28.009024102473806}
preys: {mean: 19.31, sd: 4.066852951520738, median: 20, min: 0, max: 28}
bootstrap: {mean: 0.007923783965904827, sd: 0.0017725441747978806, median: 0.00824906552919808, min: -0.0005495604493997162, max: 0.011514194369805195}
collision_penalty: {mean: 1.1479999999999999e-05, sd: 2.6072734316666423e-05, median: 0, min: 0, max: 0.000159}
collision_steps: {mean: 11.48, sd: 26.07273431666641, median: 0, min: 0, max: 159}
mean_range: {mean: 2.055032571722027, sd: 0.16700322791686079, median: 2.0382218110031385, min: 1.6136922897504644, max: 2.473938037806126}
mean_opening_deg: {mean: 89.99764428891804, sd: 0.0009056115281417223, median: 89.99782955879073, min: 89.99290259665023, max: 89.99885124761131}
