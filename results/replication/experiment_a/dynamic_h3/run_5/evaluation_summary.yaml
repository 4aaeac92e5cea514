# post-evaluation of results/experiment_a_powered/dynamic_h3/run_5/best.txt
config: "runs/replication/replication/experiment_a/dynamic_h3/run_5/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.705805738974504, sd: 5.7959548251526165, median: 25.007240494003007, min: 6.994513600894441, max: 34.009068322136535}
preys: {mean: 23.7, sd: 5.791843794980537, median: 25, min: 7, max: 34}
bootstrap: {mean: 0.005810258974505559, sd: 0.004720913148982357, median: 0.007622060908008539, min: -0.010914708521366239, max: 0.009853274995944425}
collision_penalty: {mean: 4.520000000000001e-06, sd: 1.732895049483741e-05, median: 0, min: 0, max: 9.7e-05}
collision_steps: {mean: 4.52, sd: 17.32895049483741, median: 0, min: 0, max: 97}
mean_range: {mean: 2.4748223724338767, sd: 0.10922498662962797, median: 2.4418722535161237, min: 2.3155333501046895, max: 2.781016493617106}
mean_opening_deg: {mean: 37.20097868058526, sd: 9.166787751877322, median: 33.760250835387595, min: 25.90360389207742, max: 64.09216024273596}
