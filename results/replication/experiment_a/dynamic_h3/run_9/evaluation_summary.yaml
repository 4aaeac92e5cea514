# post-evaluation of results/experiment_a_powered/dynamic_h3/run_9/best.txt
config: "runs/replication/replication/experiment_a/dynamic_h3/run_9/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 24.147153116921036, sd: 4.544040035721299, median: 25.00809637323855, min: 7.9926750553420645, max: 35.00879301724498}
preys: {mean: 24.14, sd: 4.541659021400294, median: 25, min: 8, max: 35}
bootstrap: {mean: 0.0071692069210338915, sd: 0.0031038427129851803, median: 0.008200217639457465, min: -0.007324944657935572, max: 0.009628618198539492}
collision_penalty: {mean: 1.6089999999999997e-05, sd: 3.993203695978423e-05, median: 0, min: 0, max: 0.000227}
collision_steps: {mean: 16.09, sd: 39.932036959784256, median: 0, min: 0, max: 227}
mean_range: {mean: 2.7110831435377385, sd: 0.12087920895049366, median: 2.7470220515192403, min: 2.320564748583152, max: 2.944243628117377}
mean_opening_deg: {mean: 68.73291664001725, sd: 6.798798444584565, median: 70.69908625041876, min: 32.1841996277574, max: 74.43373811680772}
