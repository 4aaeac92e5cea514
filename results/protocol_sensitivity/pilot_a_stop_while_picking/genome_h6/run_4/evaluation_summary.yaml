# post-evaluation of runs/replication/pilot_a_stop_while_picking/genome_h6/run_4/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_stop_while_picking/genome_h6/run_4/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 9.197822351354642, sd: 2.859790142354708, median: 10.006549793946709, min: 0.01474011734026534, max: 16.009968864248705}
preys: {mean: 9.19, sd: 2.859310505289094, median: 10, min: 0, max: 16}
bootstrap: {mean: 0.007852921354640836, sd: 0.0021817265612410347, median: 0.007887407559579153, min: 0.001751519433344973, max: 0.01474011734026534}
collision_penalty: {mean: 3.056999999999999e-05, sd: 3.2668291548951146e-05, median: 2.45e-05, min: 0, max: 0.00015}
collision_steps: {mean: 30.57, sd: 32.668291548951146, median: 24.5, min: 0, max: 150}
mean_range: {mean: 1.462812915088361, sd: 2.454795470863432e-15, median: 1.4628129150883586, min: 1.4628129150883586, max: 1.4628129150883586}
mean_opening_deg: {mean: 39.76639894088428, sd: 4.998856231576443e-14, median: 39.76639894088423, min: 39.76639894088423, max: 39.76639894088423}
