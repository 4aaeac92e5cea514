# post-evaluation of runs/replication/pilot_a_output_accumulation/genome_h6/run_3/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_output_accumulation/genome_h6/run_3/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 20.463881055351848, sd: 7.154203153342906, median: 22.504799015067967, min: 5.996082124092285, max: 33.00835140799169}
preys: {mean: 20.46, sd: 7.149796917367371, median: 22.5, min: 6, max: 33}
bootstrap: {mean: 0.0038811253518462635, sd: 0.004685489140254706, median: 0.0052505616605228594, min: -0.008026780793315154, max: 0.00970819867513773}
collision_penalty: {mean: 7e-08, sd: 6.999999999999991e-07, median: 0, min: 0, max: 7e-06}
collision_steps: {mean: 0.07, sd: 0.6999999999999996, median: 0, min: 0, max: 7}
mean_range: {mean: 2.159369576225734, sd: 5.802243840222657e-15, median: 2.1593695762257283, min: 2.1593695762257283, max: 2.1593695762257283}
mean_opening_deg: {mean: 30.864591702804475, sd: 7.141223187966347e-14, median: 30.864591702804546, min: 30.864591702804546, max: 30.864591702804546}
