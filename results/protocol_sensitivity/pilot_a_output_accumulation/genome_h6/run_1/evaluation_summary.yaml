# post-evaluation of runs/replication/pilot_a_output_accumulation/genome_h6/run_1/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_output_accumulation/genome_h6/run_1/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.00692828478966, sd: 4.4497042716549675, median: 23.008627859663754, min: 6.989400202901758, max: 32.0094942356254}
preys: {mean: 23, sd: 4.447221354708778, median: 23, min: 7, max: 32}
bootstrap: {mean: 0.0069400747896645985, sd: 0.0032823596780381975, median: 0.007950979039771865, min: -0.010599797098242037, max: 0.009889795717890911}
collision_penalty: {mean: 1.1789999999999999e-05, sd: 5.268398161862789e-05, median: 0, min: 0, max: 0.000424}
collision_steps: {mean: 11.79, sd: 52.68398161862794, median: 0, min: 0, max: 424}
mean_range: {mean: 2.7578785658662928, sd: 4.463264492478967e-16, median: 2.757878565866293, min: 2.757878565866293, max: 2.757878565866293}
mean_opening_deg: {mean: 19.026051700525162, sd: 1.4282446375932695e-14, median: 19.026051700525176, min: 19.026051700525176, max: 19.026051700525176}
