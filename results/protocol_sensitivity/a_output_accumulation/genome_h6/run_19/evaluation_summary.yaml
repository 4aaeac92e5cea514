# post-evaluation of results/experiment_a_powered/genome_h6/run_19/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/genome_h6/run_19/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 21.946094146152355, sd: 5.903216578078166, median: 22.00701504249144, min: 7.006824786458836, max: 32.009371762769874}
preys: {mean: 21.94, sd: 5.901241095282116, median: 22, min: 7, max: 32}
bootstrap: {mean: 0.006380756152356011, sd: 0.002460042581667888, median: 0.006957005169101355, min: -0.0030400446766078045, max: 0.009881510726329276}
collision_penalty: {mean: 0.00028661, sd: 0.0004989798055669551, median: 0, min: 0, max: 0.0021969999999999997}
collision_steps: {mean: 286.61, sd: 498.9798055669553, median: 0, min: 0, max: 2197}
mean_range: {mean: 2.174084789497122, sd: 4.01693804323107e-15, median: 2.174084789497118, min: 2.174084789497118, max: 2.174084789497118}
mean_opening_deg: {mean: 39.499606874010055, sd: 9.997712463152887e-14, median: 39.499606874009956, min: 39.499606874009956, max: 39.499606874009956}
