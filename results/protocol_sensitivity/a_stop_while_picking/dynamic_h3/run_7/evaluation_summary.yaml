# post-evaluation of results/experiment_a_powered/dynamic_h3/run_7/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/dynamic_h3/run_7/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.00878762753558008, sd: 0.002517123449633195, median: 0.009184387896321741, min: 0.0008148594483014981, max: 0.013275125709757226}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.00878762753558008, sd: 0.002517123449633195, median: 0.009184387896321741, min: 0.0008148594483014981, max: 0.013275125709757226}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.7537672095444576, sd: 0.4493941078933829, median: 2.9480704899081314, min: 0.7141652417681226, max: 2.9826444909348786}
mean_opening_deg: {mean: 55.48768331128583, sd: 14.344268280535946, median: 62.63506890724396, min: 13.230718810744097, max: 69.05836087504014}
