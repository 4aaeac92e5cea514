# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.03709620936664446, sd: 0.06890606914478616, median: 0.001070349681616001, min: 0, max: 0.6024565976334846}
preys: {mean: 0.46, sd: 0.7606409207010821, median: 0, min: 0, max: 5}
bootstrap: {mean: 0.008566793692787693, sd: 0.00798050461972625, median: 0.006555983047454063, min: 0, max: 0.03745087333881198}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.004309868246368098, sd: 0.028260529553933465, median: 8.173253691330701e-05, min: 0, max: 0.20012736265102754}
    preys: {mean: 0.02, sd: 0.14142135623730942, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0015493412318404937, sd: 0.0019194547621934138, median: 0.00040866268456653504, min: 0, max: 0.006996604892786196}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.03294182101181269, sd: 0.09356935692010906, median: 0.0008746196780644944, min: 0, max: 0.40205906563937716}
    preys: {mean: 0.16, sd: 0.46773444410699716, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.0047091050590634615, sd: 0.003656258102245193, median: 0.003781461177972628, min: 0, max: 0.013578487322492746}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.06534382452690442, sd: 0.12418873650463291, median: 0.0016140963472705866, min: 8.605753433009698e-05, max: 0.6024565976334846}
    preys: {mean: 0.32, sd: 0.6207303137828691, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.006719122634522043, sd: 0.003723917186735847, median: 0.006710076495376563, min: 0.0004302876716504849, max: 0.01508180456460561}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.010252267938649098, sd: 0.030402332282215463, median: 0.00019425831991325086, min: 0, max: 0.10113043569302531}
    preys: {mean: 0.1, sd: 0.3030457633656631, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0025226793864909763, sd: 0.002964387340876203, median: 0.001778983760134896, min: 0, max: 0.011304356930253126}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.026644854554987378, sd: 0.04874276158814241, median: 0.0007931775152617523, min: 0, max: 0.20034759961407872}
    preys: {mean: 0.26, sd: 0.4869731585445518, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.006448545549873733, sd: 0.004077753889465307, median: 0.0062760534222926195, min: 0, max: 0.015736190183335396}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.05523126110482724, sd: 0.07057444990111528, median: 0.001679906650342415, min: 0.0005951301006313567, max: 0.20161117138503787}
    preys: {mean: 0.54, sd: 0.7059513771774764, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.012312611048272406, sd: 0.004254074159159227, median: 0.012009470950135694, min: 0.004133490440109363, max: 0.023320128407094163}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.023268341892652224, sd: 0.028997811182203972, median: 0.0004482215796006375, min: 0, max: 0.10033222165698183}
    preys: {mean: 0.46, sd: 0.5788799882672805, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.005366837853044689, sd: 0.004527536695790107, median: 0.004091421734427266, min: 0, max: 0.018394043537470123}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.04165804353975158, sd: 0.04125397542357793, median: 0.050415387757564586, min: 0.00012417546085526657, max: 0.15066093007121598}
    preys: {mean: 0.82, sd: 0.8253632471802449, median: 1, min: 0, max: 3}
    bootstrap: {mean: 0.013160870795031601, sd: 0.006225569268811734, median: 0.012277243298384116, min: 0.0024835092171053316, max: 0.03272328433571522}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.0742156014838475, sd: 0.05453286176075715, median: 0.05151177715037725, min: 0.0007849111556360857, max: 0.2508371730420128}
    preys: {mean: 1.46, sd: 1.0918996739440778, median: 1, min: 0, max: 5}
    bootstrap: {mean: 0.02431202967694988, sd: 0.006313206674274628, median: 0.025158445402321438, min: 0.010885285014517177, max: 0.03745087333881198}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
