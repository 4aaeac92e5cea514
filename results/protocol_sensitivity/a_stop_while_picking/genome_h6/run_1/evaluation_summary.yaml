# post-evaluation of results/experiment_a_powered/genome_h6/run_1/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/genome_h6/run_1/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.008108909423173395, sd: 0.003514657880464822, median: 0.008818112169624666, min: 0.0003577971022214515, max: 0.013200007904067598}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.008108909423173395, sd: 0.003514657880464822, median: 0.008818112169624666, min: 0.0003577971022214515, max: 0.013200007904067598}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.4449523256672028, sd: 2.2316322462394834e-15, median: 2.444952325667205, min: 2.444952325667205, max: 2.444952325667205}
mean_opening_deg: {mean: 28.59945166437124, sd: 3.5706115939831735e-14, median: 28.599451664371205, min: 28.599451664371205, max: 28.599451664371205}
