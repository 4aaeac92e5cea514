# post-evaluation of runs/replication/pilot_a_output_accumulation/dynamic_h3/run_1/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_output_accumulation/dynamic_h3/run_1/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.63781374113013, sd: 4.0281874769796175, median: 23.00963406946376, min: 9.994688566486651, max: 34.009410171776004}
preys: {mean: 23.63, sd: 4.0268166739066364, median: 23, min: 10, max: 34}
bootstrap: {mean: 0.007821091130134768, sd: 0.0020120715806909487, median: 0.008530225174402259, min: -0.005311433513348691, max: 0.00973703368140608}
collision_penalty: {mean: 7.349999999999999e-06, sd: 2.851877814827812e-05, median: 0, min: 0, max: 0.00022099999999999998}
collision_steps: {mean: 7.35, sd: 28.518778148278205, median: 0, min: 0, max: 221}
mean_range: {mean: 1.8472070231542508, sd: 0.10950733690571567, median: 1.8336430643492043, min: 1.6740672652141566, max: 2.2501644887114756}
mean_opening_deg: {mean: 89.42549558513164, sd: 0.10479396789406106, median: 89.43964689988286, min: 89.14195008515348, max: 89.69408059197859}
