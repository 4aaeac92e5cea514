# post-evaluation of results/experiment_a_powered/genome_h6/run_16/best.txt
config: "runs/replication/replication/experiment_a/genome_h6/run_16/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 20.89634333033379, sd: 4.858608311544453, median: 22.00866041768341, min: 6.995619437121178, max: 28.009842783975824}
preys: {mean: 20.89, sd: 4.855268928044702, median: 22, min: 7, max: 28}
bootstrap: {mean: 0.006375640333790815, sd: 0.003786955132960612, median: 0.007861431872554264, min: -0.007182580200655037, max: 0.00984278397582293}
collision_penalty: {mean: 3.231e-05, sd: 0.00011140831216835673, median: 0, min: 0, max: 0.00069}
collision_steps: {mean: 32.31, sd: 111.40831216835673, median: 0, min: 0, max: 690}
mean_range: {mean: 2.160165137358567, sd: 5.355917390974761e-15, median: 2.1601651373585615, min: 2.1601651373585615, max: 2.1601651373585615}
mean_opening_deg: {mean: 67.35932715651485, sd: 5.712978550373078e-14, median: 67.3593271565148, min: 67.3593271565148, max: 67.3593271565148}
