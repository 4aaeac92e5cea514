# post-evaluation of runs/replication/pilot_a_stop_while_picking/fixed_h6/run_2/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_stop_while_picking/fixed_h6/run_2/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 11.609798304114298, sd: 4.128958753669761, median: 12.008388001306596, min: 3.0081644204004414, max: 20.00879438052142}
preys: {mean: 11.6, sd: 4.129225720459593, median: 12, min: 3, max: 20}
bootstrap: {mean: 0.009892384114299744, sd: 0.0019877628513272844, median: 0.009947325889162206, min: -0.005431666527677467, max: 0.01345378117462242}
collision_penalty: {mean: 9.408000000000002e-05, sd: 0.00016421005764052037, median: 0, min: 0, max: 0.001075}
collision_steps: {mean: 94.08, sd: 164.21005764052032, median: 0, min: 0, max: 1075}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
