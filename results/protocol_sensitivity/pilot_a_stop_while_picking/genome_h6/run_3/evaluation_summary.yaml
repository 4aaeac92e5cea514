# post-evaluation of runs/replication/pilot_a_stop_while_picking/genome_h6/run_3/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_stop_while_picking/genome_h6/run_3/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 15.407855639245415, sd: 4.418054670474092, median: 17.007250749639567, min: 3.012743751461935, max: 25.010558183366864}
preys: {mean: 15.4, sd: 4.415308539043392, median: 17, min: 3, max: 25}
bootstrap: {mean: 0.00785782924541531, sd: 0.004105588776120285, median: 0.009779237996200793, min: -0.005940766942910658, max: 0.012743751461934924}
collision_penalty: {mean: 2.19e-06, sd: 8.716285697683187e-06, median: 0, min: 0, max: 6.2e-05}
collision_steps: {mean: 2.19, sd: 8.71628569768317, median: 0, min: 0, max: 62}
mean_range: {mean: 2.0496333360698036, sd: 4.463264492478967e-16, median: 2.049633336069804, min: 2.049633336069804, max: 2.049633336069804}
mean_opening_deg: {mean: 48.43571110768781, sd: 6.427100869169712e-14, median: 48.435711107687744, min: 48.435711107687744, max: 48.435711107687744}
