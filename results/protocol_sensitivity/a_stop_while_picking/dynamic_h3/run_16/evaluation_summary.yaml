# post-evaluation of results/experiment_a_powered/dynamic_h3/run_16/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/dynamic_h3/run_16/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.007961808208619648, sd: 0.0034602623426078626, median: 0.008445710274643975, min: -0.0022257953214317697, max: 0.01310172738568941}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.007961808208619648, sd: 0.0034602623426078626, median: 0.008445710274643975, min: -0.0022257953214317697, max: 0.01310172738568941}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.3494495354464022, sd: 0.44506101693076433, median: 2.4698626776214043, min: 0.7796699794801857, max: 2.9263785123042934}
mean_opening_deg: {mean: 59.75770624807633, sd: 15.231452557296036, median: 64.05065245810422, min: 20.438308134478724, max: 79.47838734288156}
