# post-evaluation of results/experiment_a_powered/genome_h6/run_5/best.txt
config: "runs/replication/replication/experiment_a/genome_h6/run_5/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 19.324430227406737, sd: 6.145816107558924, median: 21.007881959727207, min: 0.9919435973983073, max: 29.0096207714591}
preys: {mean: 19.32, sd: 6.141233383836465, median: 21, min: 1, max: 29}
bootstrap: {mean: 0.004441537406742364, sd: 0.004938141567722377, median: 0.006795221993256294, min: -0.008540998579348372, max: 0.009882765989209315}
collision_penalty: {mean: 1.131e-05, sd: 5.307393261510147e-05, median: 0, min: 0, max: 0.000483}
collision_steps: {mean: 11.31, sd: 53.07393261510137, median: 0, min: 0, max: 483}
mean_range: {mean: 2.263963652648528, sd: 1.785305796991587e-15, median: 2.26396365264853, min: 2.26396365264853, max: 2.26396365264853}
mean_opening_deg: {mean: 47.451615255540155, sd: 4.2847339127798087e-14, median: 47.4516152555402, min: 47.4516152555402, max: 47.4516152555402}
