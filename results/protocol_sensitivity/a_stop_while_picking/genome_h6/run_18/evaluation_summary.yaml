# post-evaluation of results/experiment_a_powered/genome_h6/run_18/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/genome_h6/run_18/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.008503179837002495, sd: 0.003176968079730867, median: 0.00897405368990202, min: -0.0004703404130905514, max: 0.013414505168242165}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.008503179837002495, sd: 0.003176968079730867, median: 0.00897405368990202, min: -0.0004703404130905514, max: 0.013414505168242165}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.2470153947603815, sd: 2.6779586954873804e-15, median: 2.247015394760379, min: 2.247015394760379, max: 2.247015394760379}
mean_opening_deg: {mean: 22.68860594130981, sd: 1.7853057969915867e-14, median: 22.688605941309792, min: 22.688605941309792, max: 22.688605941309792}
