# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.009244030159629291, sd: 0.02763256396017195, median: 6.640902967154839e-05, min: 0, max: 0.20007818745053219}
preys: {mean: 0.13555555555555557, sd: 0.3912492444647476, median: 0, min: 0, max: 2}
bootstrap: {mean: 0.0016651003983115273, sd: 0.002462275374185767, median: 0.0003935813645853188, min: 0, max: 0.015266778069533986}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 5.821432684567673e-05, sd: 0.00018011702988424299, median: 3.0167507639541607e-07, min: 0, max: 0.001086532557606866}
    preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
    bootstrap: {mean: 0.0002910716342283837, sd: 0.0009005851494212151, median: 1.5083753819770802e-06, min: 0, max: 0.005432662788034329}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.00010245093299332913, sd: 0.0001695289999434761, median: 2.1079613064828855e-05, min: 0, max: 0.0006439882593471463}
    preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
    bootstrap: {mean: 0.0005122546649666455, sd: 0.0008476449997173808, median: 0.00010539806532414427, min: 0, max: 0.0032199412967357315}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.008180529155666572, sd: 0.0395616624262589, median: 8.55244854930465e-05, min: 1.4852985143443056e-07, max: 0.20007818745053219}
    preys: {mean: 0.04, sd: 0.1979486637221575, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0009026457783328722, sd: 0.0009985171479908355, median: 0.000398617645515798, min: 7.426492571721527e-07, max: 0.0037661231124891995}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 4.134836160128068e-05, sd: 7.980580631966217e-05, median: 8.46245438679114e-06, min: 0, max: 0.00036691045270067834}
    preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
    bootstrap: {mean: 0.00041348361601280687, sd: 0.0007980580631966217, median: 8.462454386791142e-05, min: 0, max: 0.0036691045270067836}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.018088126883137004, sd: 0.038776250712626796, median: 5.942907397625878e-05, min: 0, max: 0.10005031842469583}
    preys: {mean: 0.18, sd: 0.38808793449160356, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.000881268831370053, sd: 0.0012974819761523084, median: 0.0002907588847225539, min: 0, max: 0.005794487815687738}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.012252685646850251, sd: 0.03283148620114683, median: 0.00027795269024718264, min: 7.873271207652341e-06, max: 0.10059947989350873}
    preys: {mean: 0.12, sd: 0.32826072265931605, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.00252685646850252, sd: 0.0020611958097655463, median: 0.002303084003932178, min: 7.873271207652341e-05, max: 0.007339930944328952}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.009063730391181383, sd: 0.02186719284577313, median: 3.5308448159639534e-05, min: 0, max: 0.1000631605849988}
    preys: {mean: 0.18, sd: 0.4375255094603873, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.0012746078236276675, sd: 0.0020217956187566347, median: 0.00030406748684742933, min: 0, max: 0.009978135570190538}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.010142091146406932, sd: 0.02473839884267761, median: 0.00017003842305501893, min: 5.741395701281572e-06, max: 0.10027361512500303}
    preys: {mean: 0.2, sd: 0.49487165930539323, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.002841822928138601, sd: 0.0023300190165150433, median: 0.0025160238387793446, min: 8.601158739704913e-05, max: 0.010350922534289906}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.025267094591981218, sd: 0.03389687695957989, median: 0.00046682451178096316, min: 2.3978015222166307e-05, max: 0.1007633389034767}
    preys: {mean: 0.5, sd: 0.6776309271789385, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.0053418918396241945, sd: 0.003836745398022177, median: 0.004309183615445194, min: 0.00047956030444332615, max: 0.015266778069533986}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
