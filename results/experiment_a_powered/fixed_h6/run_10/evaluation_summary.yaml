# post-evaluation of best.txt
samples: 100
failed: 0
fitness: {mean: 21.167915111116443, sd: 3.58992334772871, median: 21.007677825560947, min: 10.00999454063963, max: 31.009381414180666}
preys: {mean: 21.16, sd: 3.5893219865640815, median: 21, min: 10, max: 31}
bootstrap: {mean: 0.007917291116443247, sd: 0.001355444209692816, median: 0.00818986278852316, min: 0.0029391311508122483, max: 0.009994540639630612}
collision_penalty: {mean: 2.18e-06, sd: 5.900487909974697e-06, median: 0, min: 0, max: 2.6e-05}
collision_steps: {mean: 2.18, sd: 5.900487909974695, median: 0, min: 0, max: 26}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
