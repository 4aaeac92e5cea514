# post-evaluation of results/experiment_a_powered/dynamic_h3/run_16/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/dynamic_h3/run_16/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 24.51755670514187, sd: 4.226992565342446, median: 25.008063168591065, min: 6.9916048172591365, max: 34.00930275299163}
preys: {mean: 24.51, sd: 4.224734765447867, median: 25, min: 7, max: 34}
bootstrap: {mean: 0.007567315141871743, sd: 0.0031351145215353276, median: 0.008244992989001197, min: -0.014378928222247029, max: 0.009836985049006932}
collision_penalty: {mean: 1.0610000000000002e-05, sd: 2.7877037000355543e-05, median: 0, min: 0, max: 0.000149}
collision_steps: {mean: 10.61, sd: 27.877037000355546, median: 0, min: 0, max: 149}
mean_range: {mean: 2.595469801705663, sd: 0.05730855610358363, median: 2.588064331450533, min: 2.4991659052738666, max: 2.829505623856865}
mean_opening_deg: {mean: 49.851075610250724, sd: 3.6785815761900693, median: 48.97255835568063, min: 44.62116453318756, max: 68.6852836921106}
