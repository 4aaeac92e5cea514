# post-evaluation of results/experiment_a_powered/genome_h6/run_11/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/genome_h6/run_11/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.55709786485891, sd: 4.1923129693182775, median: 23.507011358582055, min: 9.007245594571465, max: 31.009145606346433}
preys: {mean: 22.55, sd: 4.190838974851135, median: 23.5, min: 9, max: 31}
bootstrap: {mean: 0.007097864858910834, sd: 0.0020944830558621286, median: 0.007757900120242001, min: -0.0035855972640229106, max: 0.009541182814720139}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 19.524192834701307, sd: 2.856489275186539e-14, median: 19.524192834701278, min: 19.524192834701278, max: 19.524192834701278}
