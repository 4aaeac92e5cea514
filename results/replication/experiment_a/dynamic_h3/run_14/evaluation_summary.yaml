# post-evaluation of results/experiment_a_powered/dynamic_h3/run_14/best.txt
config: "runs/replication/replication/experiment_a/dynamic_h3/run_14/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 25.936868723083748, sd: 5.214313555941447, median: 26.00821708916989, min: 9.99207340572742, max: 38.00988533812338}
preys: {mean: 25.93, sd: 5.211205874523349, median: 26, min: 10, max: 38}
bootstrap: {mean: 0.006874553083731817, sd: 0.003684104684770775, median: 0.008027662878222113, min: -0.008081870908787737, max: 0.009885338123384848}
collision_penalty: {mean: 5.830000000000001e-06, sd: 1.87950428667677e-05, median: 0, min: 0, max: 0.000122}
collision_steps: {mean: 5.83, sd: 18.79504286676771, median: 0, min: 0, max: 122}
mean_range: {mean: 1.2623776008462406, sd: 0.2517070918012615, median: 1.1905498904928584, min: 0.996157792371216, max: 2.283819796322963}
mean_opening_deg: {mean: 89.99829175021941, sd: 0.0015265544934405966, median: 89.9988497132396, min: 89.99160143481399, max: 89.9992660933801}
