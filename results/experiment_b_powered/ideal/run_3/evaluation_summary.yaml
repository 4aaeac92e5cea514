# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.05666070424760128, sd: 0.07695075707364885, median: 0.006629517082804938, min: 0, max: 0.4073430275028656}
preys: {mean: 0.6555555555555556, sd: 0.9551304568262087, median: 0, min: 0, max: 6}
bootstrap: {mean: 0.048130165369973464, sd: 0.03499945553865018, median: 0.03712857146456022, min: 0, max: 0.13862112700932025}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.029909261914683995, sd: 0.07056856991396794, median: 0.001800157378138108, min: 0, max: 0.20594637926151194}
    preys: {mean: 0.14, sd: 0.35050983275386566, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.009546309573419955, sd: 0.009627795358711746, median: 0.0067376230563336945, min: 0, max: 0.030436865102542742}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.056758221031528285, sd: 0.09788705145298193, median: 0.006142228754610167, min: 0, max: 0.4065689609880853}
    preys: {mean: 0.26, sd: 0.4869731585445518, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.0237911051576414, sd: 0.010744204381787244, median: 0.026961855948845613, min: 0, max: 0.03652188722718388}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.06227252964759851, sd: 0.10729046424907758, median: 0.00665882634274507, min: 0.0029714104258158386, max: 0.4073430275028656}
    preys: {mean: 0.28, sd: 0.5360475154083921, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.03136264823799247, sd: 0.004849061162844503, median: 0.0321255413507809, min: 0.014857052129079193, max: 0.038833680828376606}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.03303634523879316, sd: 0.046909905980327786, median: 0.004218706842249348, min: 0, max: 0.10618015461833877}
    preys: {mean: 0.3, sd: 0.4629100498862757, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.030363452387931634, sd: 0.020716927474037423, median: 0.03214912005277873, min: 0, max: 0.07164179111558676}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.05029017639267905, sd: 0.07103118284386688, median: 0.005517469031016407, min: 6.874974259932366e-05, max: 0.3037619917610425}
    preys: {mean: 0.46, sd: 0.7059513771774766, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.04290176392679049, sd: 0.017009221769794025, median: 0.0447811466987155, min: 0.0006874974259932366, max: 0.06866930332252505}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.07983898710165885, sd: 0.0851097956734894, median: 0.10430319161595647, min: 0.003370119355459404, max: 0.30609478126121825}
    preys: {mean: 0.74, sd: 0.852607046364387, median: 1, min: 0, max: 3}
    bootstrap: {mean: 0.05838987101658852, sd: 0.009806773971202928, median: 0.060240144871977624, min: 0.03370119355459404, max: 0.07223145448672501}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.02505718133202234, sd: 0.027409758755114116, median: 0.004372781947496136, min: 0.00014126282823405845, max: 0.10233524083962146}
    preys: {mean: 0.46, sd: 0.5424810727442152, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.04114362664044696, sd: 0.028969808984279647, median: 0.0342432258109179, min: 0.002825256564681169, max: 0.11410918958429252}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.06515157475875731, sd: 0.059253676277644066, median: 0.05429134767829176, min: 0.00033093505963635117, max: 0.2544724499612346}
    preys: {mean: 1.22, sd: 1.1830434635864797, median: 1, min: 0, max: 5}
    bootstrap: {mean: 0.08303149517514619, sd: 0.027094769967650926, median: 0.08649382541763527, min: 0.006618701192727023, max: 0.128622957783919}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.10763206081069013, sd: 0.06139398457525902, median: 0.1051463435371954, min: 0.00558639846150046, max: 0.30508504884625176}
    preys: {mean: 2.04, sd: 1.2282391577259817, median: 2, min: 0, max: 6}
    bootstrap: {mean: 0.11264121621380331, sd: 0.014060895119022282, median: 0.11371747422526216, min: 0.06541686254548101, max: 0.13862112700932025}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
