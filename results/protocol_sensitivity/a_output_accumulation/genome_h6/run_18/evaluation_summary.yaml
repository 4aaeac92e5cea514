# post-evaluation of results/experiment_a_powered/genome_h6/run_18/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/genome_h6/run_18/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.646101708031757, sd: 4.502904866975059, median: 23.006380320390733, min: 8.996617465666555, max: 32.00868140184947}
preys: {mean: 22.64, sd: 4.500325465222409, median: 23, min: 9, max: 32}
bootstrap: {mean: 0.006134788031747844, sd: 0.003124079916902571, median: 0.007082229031093323, min: -0.005475197264672343, max: 0.009399566726820454}
collision_penalty: {mean: 3.308e-05, sd: 7.325418318113541e-05, median: 0, min: 0, max: 0.000317}
collision_steps: {mean: 33.08, sd: 73.25418318113543, median: 0, min: 0, max: 317}
mean_range: {mean: 2.2470153947603815, sd: 2.6779586954873804e-15, median: 2.247015394760379, min: 2.247015394760379, max: 2.247015394760379}
mean_opening_deg: {mean: 22.68860594130981, sd: 1.7853057969915867e-14, median: 22.688605941309792, min: 22.688605941309792, max: 22.688605941309792}
