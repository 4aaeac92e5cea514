# post-evaluation of best.txt
samples: 100
failed: 0
fitness: {mean: 22.28728265242994, sd: 4.077721532057625, median: 23.00818674910846, min: 5.992850334129449, max: 32.00886309496509}
preys: {mean: 22.28, sd: 4.075251742859178, median: 23, min: 6, max: 32}
bootstrap: {mean: 0.007305942429945926, sd: 0.003035120515678302, median: 0.008222290818858918, min: -0.007149665870550737, max: 0.009951383353644793}
collision_penalty: {mean: 2.3289999999999996e-05, sd: 5.1370567959924816e-05, median: 0, min: 0, max: 0.000317}
collision_steps: {mean: 23.29, sd: 51.37056795992481, median: 0, min: 0, max: 317}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
