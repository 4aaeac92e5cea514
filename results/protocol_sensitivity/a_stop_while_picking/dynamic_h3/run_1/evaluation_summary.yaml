# post-evaluation of results/experiment_a_powered/dynamic_h3/run_1/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/dynamic_h3/run_1/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.008109756259137096, sd: 0.0035144013395072065, median: 0.008818112169624666, min: 0.0003577971022214515, max: 0.013200007904067598}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.008109756259137096, sd: 0.0035144013395072065, median: 0.008818112169624666, min: 0.0003577971022214515, max: 0.013200007904067598}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.9911186578751687, sd: 0.015078383511317734, median: 2.998170447524055, min: 2.926830030491483, max: 2.99979699272005}
mean_opening_deg: {mean: 64.8027110321911, sd: 24.98680488256977, median: 73.47210738635548, min: 4.120908071592754, max: 89.33649001785312}
