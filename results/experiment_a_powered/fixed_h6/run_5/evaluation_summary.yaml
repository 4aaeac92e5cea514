# post-evaluation of best.txt
samples: 100
failed: 0
fitness: {mean: 21.557459359261262, sd: 4.019855703763413, median: 22.007978997687815, min: 11.002559034512783, max: 31.009473124370935}
preys: {mean: 21.55, sd: 4.018580582617438, median: 22, min: 11, max: 31}
bootstrap: {mean: 0.0075507692612580765, sd: 0.0016853445704222184, median: 0.008003892047277238, min: 0.0020926729100363135, max: 0.009747570554254629}
collision_penalty: {mean: 9.141e-05, sd: 0.0001752048206868728, median: 0, min: 0, max: 0.000928}
collision_steps: {mean: 91.41, sd: 175.20482068687264, median: 0, min: 0, max: 928}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
