# post-evaluation of runs/replication/pilot_a_output_accumulation/genome_h6/run_5/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_output_accumulation/genome_h6/run_5/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 26.24714484998165, sd: 4.357111802215211, median: 27.00486183654663, min: 11.999192396850605, max: 36.009220747000775}
preys: {mean: 26.24, sd: 4.355699853309594, median: 27, min: 12, max: 36}
bootstrap: {mean: 0.0071452299816531385, sd: 0.0018098146012029547, median: 0.007646908711143759, min: -0.0008076031493947636, max: 0.009347119763189606}
collision_penalty: {mean: 3.7999999999999996e-07, sd: 3.7999999999999895e-06, median: 0, min: 0, max: 3.7999999999999995e-05}
collision_steps: {mean: 0.38, sd: 3.7999999999999883, median: 0, min: 0, max: 38}
mean_range: {mean: 2.354069409455406, sd: 3.124285144735277e-15, median: 2.354069409455409, min: 2.354069409455409, max: 2.354069409455409}
mean_opening_deg: {mean: 28.29580088959801, sd: 7.141223187966347e-15, median: 28.295800889598002, min: 28.295800889598002, max: 28.295800889598002}
