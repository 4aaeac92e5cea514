# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.03923444920030833, sd: 0.06379758081144307, median: 0.00563572286589737, min: 0, max: 0.40599094722825957}
preys: {mean: 0.44222222222222224, sd: 0.7326277228930128, median: 0, min: 0, max: 4}
bootstrap: {mean: 0.04413718071429923, sd: 0.03162035778938766, median: 0.03545330394785775, min: 0, max: 0.1323727967061295}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.018061719920263997, sd: 0.05479611574176315, median: 0.002179662288635075, min: 0, max: 0.20441933462290085}
    preys: {mean: 0.08, sd: 0.2740475156178698, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.010308599601319966, sd: 0.007731634623755401, median: 0.00838382906394199, min: 0, max: 0.03431576713585509}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.04034446964136444, sd: 0.07740372734704865, median: 0.00488927150044275, min: 0, max: 0.2050733338567416}
    preys: {mean: 0.18, sd: 0.38808793449160356, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0217223482068222, sd: 0.008102990745176716, median: 0.021773385817487723, min: 0, max: 0.03784766711982724}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.04599200211210908, sd: 0.09898067310595518, median: 0.006397425798307096, min: 0.0013631641360352918, max: 0.405640241263754}
    preys: {mean: 0.2, sd: 0.49487165930539356, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.02996001056054541, sd: 0.006174359673822428, median: 0.030903278768312042, min: 0.006815820680176459, max: 0.03817385537236046}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.024118073183119454, sd: 0.042051408555493164, median: 0.0022789154240993263, min: 1.6542991783036985e-05, max: 0.10422379759270313}
    preys: {mean: 0.22, sd: 0.4184519575964803, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.02118073183119448, sd: 0.014162554717480236, median: 0.018748698984430892, min: 0.00016542991783036984, max: 0.06345311639007305}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.03800511159953109, sd: 0.05906254042913167, median: 0.004658106883490555, min: 0.0008004583423425881, max: 0.2060346979449285}
    preys: {mean: 0.34, sd: 0.5928141120356123, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.04005111599531089, sd: 0.013781252357841256, median: 0.040377373473878875, min: 0.00800458342342588, max: 0.0710821103753914}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.0497761506694239, sd: 0.07600687065316122, median: 0.006839316195284521, min: 0.003628177164375861, max: 0.40599094722825957}
    preys: {mean: 0.44, sd: 0.7602362683228612, median: 0, min: 0, max: 4}
    bootstrap: {mean: 0.05776150669423902, sd: 0.010505834234585804, median: 0.056771274441832054, min: 0.036281771643758606, max: 0.07730684786632352}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.021760148253826744, sd: 0.028557593102024072, median: 0.0023643566678775334, min: 0.00023016443342501695, max: 0.10149655304187324}
    preys: {mean: 0.4, sd: 0.5714285714285714, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.03520296507653514, sd: 0.017973923012287566, median: 0.03207180436985567, min: 0.004603288668500339, max: 0.08690347423123715}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.0478501230288997, sd: 0.04478296134200528, median: 0.053397141172266904, min: 0.0018485764218550264, max: 0.20332334216093217}
    preys: {mean: 0.88, sd: 0.8953394066281372, median: 1, min: 0, max: 4}
    bootstrap: {mean: 0.07700246057799412, sd: 0.02057976291123827, median: 0.0752441898024327, min: 0.036971528437100526, max: 0.1323727967061295}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.0672022443942366, sd: 0.05109685355982905, median: 0.05588499915435799, min: 0.0038080660982553875, max: 0.20571331285883865}
    preys: {mean: 1.24, sd: 1.0214035960982555, median: 1, min: 0, max: 4}
    bootstrap: {mean: 0.10404488788473222, sd: 0.016593541095733303, median: 0.10541622018477809, min: 0.06050787821537233, max: 0.12917475253410224}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
