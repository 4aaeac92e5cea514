# post-evaluation of results/experiment_a_powered/genome_h6/run_17/best.txt
config: "runs/replication/replication/experiment_a/genome_h6/run_17/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 19.9543587773475, sd: 6.86565577142356, median: 21.506244810617694, min: 3.9922151549974276, max: 32.008726177242714}
preys: {mean: 19.95, sd: 6.861361587052733, median: 21.5, min: 4, max: 32}
bootstrap: {mean: 0.004532117347498248, sd: 0.004565569184910325, median: 0.006172055377090448, min: -0.009853351719320034, max: 0.009444968770051911}
collision_penalty: {mean: 0.00017334000000000002, sd: 0.00030999358807314817, median: 0, min: 0, max: 0.001065}
collision_steps: {mean: 173.34, sd: 309.9935880731479, median: 0, min: 0, max: 1065}
mean_range: {mean: 2.1206372679388887, sd: 1.3389793477436902e-15, median: 2.1206372679388874, min: 2.1206372679388874, max: 2.1206372679388874}
mean_opening_deg: {mean: 18.185312069446567, sd: 2.1423669563899043e-14, median: 18.185312069446546, min: 18.185312069446546, max: 18.185312069446546}
