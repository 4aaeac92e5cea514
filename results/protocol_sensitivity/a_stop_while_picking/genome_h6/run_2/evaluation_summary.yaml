# post-evaluation of results/experiment_a_powered/genome_h6/run_2/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/genome_h6/run_2/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.008668242835644052, sd: 0.0028890255956906703, median: 0.008923954934599333, min: 0.00147065010521093, max: 0.01315540551516597}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.008668242835644052, sd: 0.0028890255956906703, median: 0.008923954934599333, min: 0.00147065010521093, max: 0.01315540551516597}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 1.4542073656380408, sd: 0, median: 1.4542073656380408, min: 1.4542073656380408, max: 1.4542073656380408}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
