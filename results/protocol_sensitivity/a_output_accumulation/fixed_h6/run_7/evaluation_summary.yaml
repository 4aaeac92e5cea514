# post-evaluation of results/experiment_a_powered/fixed_h6/run_7/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/fixed_h6/run_7/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 20.347648904217607, sd: 3.41858500108136, median: 20.007740760113073, min: 11.010309490009433, max: 31.009552051278774}
preys: {mean: 20.34, sd: 3.417778828597914, median: 20, min: 11, max: 31}
bootstrap: {mean: 0.007745404217613783, sd: 0.0018467211665975697, median: 0.008160750362329081, min: -0.00034047702840221087, max: 0.010836855481751962}
collision_penalty: {mean: 9.649999999999997e-05, sd: 0.0001669781634547075, median: 7e-06, min: 0, max: 0.0009559999999999999}
collision_steps: {mean: 96.5, sd: 166.97816345470767, median: 7, min: 0, max: 956}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
