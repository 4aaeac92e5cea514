# post-evaluation of results/experiment_a_powered/dynamic_h3/run_13/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/dynamic_h3/run_13/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.197693460020304, sd: 3.3969848874800004, median: 23.008984259364524, min: 12.997029629930038, max: 30.008927136925045}
preys: {mean: 23.19, sd: 3.395466377273072, median: 23, min: 13, max: 30}
bootstrap: {mean: 0.007693460020308412, sd: 0.0020953410937218746, median: 0.008174062304458253, min: -0.002970370069961108, max: 0.00962467315381919}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.7042511976823906, sd: 0.04879762299512679, median: 2.6989298336451713, min: 2.6011852521656533, max: 2.863476818897422}
mean_opening_deg: {mean: 39.59739430382781, sd: 4.281876022126701, median: 39.690532950503226, min: 28.560355904617325, max: 50.7257909260849}
