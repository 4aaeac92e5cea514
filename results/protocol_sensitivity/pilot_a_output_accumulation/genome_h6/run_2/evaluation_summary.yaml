# post-evaluation of runs/replication/pilot_a_output_accumulation/genome_h6/run_2/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_output_accumulation/genome_h6/run_2/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 16.374265747895716, sd: 5.6719196278536, median: 17.002047127740667, min: 1.9943164386829182, max: 30.0099717972648}
preys: {mean: 16.37, sd: 5.668725116324167, median: 17, min: 2, max: 30}
bootstrap: {mean: 0.004519347895719385, sd: 0.0039544273268143255, median: 0.005376272204808952, min: -0.006035154538907119, max: 0.009971797264800762}
collision_penalty: {mean: 0.0002536, sd: 0.00045047131322694056, median: 0, min: 0, max: 0.002105}
collision_steps: {mean: 253.6, sd: 450.4713132269405, median: 0, min: 0, max: 2105}
mean_range: {mean: 2.0318187826214857, sd: 3.124285144735277e-15, median: 2.031818782621489, min: 2.031818782621489, max: 2.031818782621489}
mean_opening_deg: {mean: 46.14539559988004, sd: 2.1423669563899043e-14, median: 46.14539559988002, min: 46.14539559988002, max: 46.14539559988002}
