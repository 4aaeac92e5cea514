# post-evaluation of runs/replication/pilot_a_stop_while_picking/fixed_h6/run_3/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_stop_while_picking/fixed_h6/run_3/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 12.289726649426072, sd: 3.5456536747522724, median: 13.009985794534039, min: 0.011931183201398757, max: 19.010169005291377}
preys: {mean: 12.28, sd: 3.5450349402047823, median: 13, min: 0, max: 19}
bootstrap: {mean: 0.009783159426077053, sd: 0.002200859006421232, median: 0.010165602027625852, min: -0.004121842578483382, max: 0.012191335590184258}
collision_penalty: {mean: 5.6509999999999986e-05, sd: 0.0002459675389193061, median: 0, min: 0, max: 0.002202}
collision_steps: {mean: 56.51, sd: 245.96753891930544, median: 0, min: 0, max: 2202}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
