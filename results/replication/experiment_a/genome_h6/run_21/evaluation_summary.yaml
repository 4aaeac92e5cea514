# post-evaluation of results/experiment_a_powered/genome_h6/run_21/best.txt
config: "runs/replication/replication/experiment_a/genome_h6/run_21/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.19629308625992, sd: 4.902579376831876, median: 23.00787774916886, min: 10.998857110619436, max: 32.009664216339345}
preys: {mean: 22.19, sd: 4.900412268783149, median: 23, min: 11, max: 32}
bootstrap: {mean: 0.006293616259916165, sd: 0.0031785213181711007, median: 0.007688218944385277, min: -0.005266291365256351, max: 0.010225544071739659}
collision_penalty: {mean: 5.3e-07, sd: 5.299999999999997e-06, median: 0, min: 0, max: 5.3e-05}
collision_steps: {mean: 0.53, sd: 5.300000000000003, median: 0, min: 0, max: 53}
mean_range: {mean: 2.5495657104477303, sd: 6.248570289470554e-15, median: 2.5495657104477365, min: 2.5495657104477365, max: 2.5495657104477365}
mean_opening_deg: {mean: 33.84696516449425, sd: 4.998856231576443e-14, median: 33.8469651644943, min: 33.8469651644943, max: 33.8469651644943}
