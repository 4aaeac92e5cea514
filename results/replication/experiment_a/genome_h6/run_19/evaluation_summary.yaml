# post-evaluation of results/experiment_a_powered/genome_h6/run_19/best.txt
config: "runs/replication/replication/experiment_a/genome_h6/run_19/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 21.856203476664074, sd: 5.598239534144989, median: 23.006929536166673, min: 7.002421158494154, max: 34.009677477425065}
preys: {mean: 21.85, sd: 5.596490603110762, median: 23, min: 7, max: 34}
bootstrap: {mean: 0.0065797866640750465, sd: 0.002352054706765574, median: 0.007152344461853845, min: -0.0029023578724127006, max: 0.009677477425064937}
collision_penalty: {mean: 0.00037631000000000003, sd: 0.0005600291423694219, median: 0, min: 0, max: 0.001976}
collision_steps: {mean: 376.31, sd: 560.029142369422, median: 0, min: 0, max: 1976}
mean_range: {mean: 2.174084789497122, sd: 4.01693804323107e-15, median: 2.174084789497118, min: 2.174084789497118, max: 2.174084789497118}
mean_opening_deg: {mean: 39.499606874010055, sd: 9.997712463152887e-14, median: 39.499606874009956, min: 39.499606874009956, max: 39.499606874009956}
