# post-evaluation of results/experiment_c_powered/onboard/run_5/best.txt
config: "runs/replication/protocol_sensitivity/c_output_accumulation/onboard/run_5/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 2.17459697245377, sd: 3.5506453945344805, median: 0.5539937955209039, min: 0.012042944202326641, max: 15.047320052970836}
foraged: {mean: 2.13, sd: 3.538118543559958, median: 0.5, min: 0, max: 15}
bootstrap_cluster: {mean: 0.024158309150929133, sd: 0.004634269218328717, median: 0.02429349333658036, min: 0.012042944202326641, max: 0.033246795061437566}
bootstrap_nest: {mean: 0.0204386633028405, sd: 0.017984862199679683, median: 0.01974461056989551, min: 0, max: 0.07592504587635102}
clusters_depleted: {mean: 0.11, sd: 0.3144660377352203, median: 0, min: 0, max: 1}
nest_distance: {mean: 34.955447536056425, sd: 3.6704841171861564, median: 34.769117638311656, min: 25.34300613300204, max: 47.895132840597554}
carrying: {mean: 0.05655440000000001, sd: 0.048101177883475774, median: 0.05982, min: 0, max: 0.19406}
