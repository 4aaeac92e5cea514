# post-evaluation of runs/replication/pilot_a_stop_while_picking/genome_h6/run_5/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_stop_while_picking/genome_h6/run_5/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 20.087014959026682, sd: 4.833050195554199, median: 21.009608319808954, min: 4.996043053786693, max: 28.00967723573027}
preys: {mean: 20.08, sd: 4.829789714559909, median: 21, min: 5, max: 28}
bootstrap: {mean: 0.007016519026682631, sd: 0.004049299109319566, median: 0.008761946160751696, min: -0.0075376020105756515, max: 0.010367211253998863}
collision_penalty: {mean: 1.5599999999999999e-06, sd: 9.047930730562125e-06, median: 0, min: 0, max: 8.499999999999999e-05}
collision_steps: {mean: 1.56, sd: 9.047930730562127, median: 0, min: 0, max: 85}
mean_range: {mean: 2.34671547086873, sd: 8.926528984957934e-16, median: 2.346715470868729, min: 2.346715470868729, max: 2.346715470868729}
mean_opening_deg: {mean: 53.78705251364374, sd: 1.071183478194952e-13, median: 53.78705251364363, min: 53.78705251364363, max: 53.78705251364363}
