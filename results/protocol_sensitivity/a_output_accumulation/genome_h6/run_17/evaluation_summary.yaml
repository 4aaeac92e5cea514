# post-evaluation of results/experiment_a_powered/genome_h6/run_17/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/genome_h6/run_17/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 19.63520249425513, sd: 6.108756043316526, median: 21.0082396338939, min: 3.9959586735471153, max: 30.009014825092766}
preys: {mean: 19.63, sd: 6.104568582279798, median: 21, min: 4, max: 30}
bootstrap: {mean: 0.005361854255129794, sd: 0.004818695379127996, median: 0.007327842677561474, min: -0.020504503639285163, max: 0.009690396558256265}
collision_penalty: {mean: 0.00015936, sd: 0.0003162713807201439, median: 4.5e-06, min: 0, max: 0.001258}
collision_steps: {mean: 159.36, sd: 316.271380720144, median: 4.5, min: 0, max: 1258}
mean_range: {mean: 2.1206372679388887, sd: 1.3389793477436902e-15, median: 2.1206372679388874, min: 2.1206372679388874, max: 2.1206372679388874}
mean_opening_deg: {mean: 18.185312069446567, sd: 2.1423669563899043e-14, median: 18.185312069446546, min: 18.185312069446546, max: 18.185312069446546}
