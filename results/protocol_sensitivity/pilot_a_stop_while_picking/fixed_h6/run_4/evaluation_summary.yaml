# post-evaluation of runs/replication/pilot_a_stop_while_picking/fixed_h6/run_4/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_stop_while_picking/fixed_h6/run_4/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 9.908607885353321, sd: 3.173554625746504, median: 10.00950174460052, min: 2.006797274257647, max: 18.010067497596964}
preys: {mean: 9.9, sd: 3.1734377370143987, median: 10, min: 2, max: 18}
bootstrap: {mean: 0.008616775353319311, sd: 0.0013659235180977156, median: 0.008666015970207584, min: 0.003475491683130008, max: 0.011694552458227793}
collision_penalty: {mean: 8.89e-06, sd: 2.4161031735947367e-05, median: 0, min: 0, max: 0.000169}
collision_steps: {mean: 8.89, sd: 24.161031735947297, median: 0, min: 0, max: 169}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
