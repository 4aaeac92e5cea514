# post-evaluation of results/experiment_a_powered/genome_h6/run_7/best.txt
config: "runs/replication/replication/experiment_a/genome_h6/run_7/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.055783700566536, sd: 6.099750436486789, median: 25.005937199344523, min: 4.994497606717032, max: 34.008705400669065}
preys: {mean: 23.05, sd: 6.095825695432153, median: 25, min: 5, max: 34}
bootstrap: {mean: 0.005784840566539345, sd: 0.004335494336868725, median: 0.007687270127940072, min: -0.006791477857152996, max: 0.009824710195349196}
collision_penalty: {mean: 1.1399999999999999e-06, sd: 8.360585741405553e-06, median: 0, min: 0, max: 7.999999999999999e-05}
collision_steps: {mean: 1.14, sd: 8.360585741405565, median: 0, min: 0, max: 80}
mean_range: {mean: 2.1987733223228934, sd: 1.785305796991587e-15, median: 2.198773322322895, min: 2.198773322322895, max: 2.198773322322895}
mean_opening_deg: {mean: 47.15737959305768, sd: 5.712978550373078e-14, median: 47.15737959305762, min: 47.15737959305762, max: 47.15737959305762}
