# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.012284138003744432, sd: 0.03557700143945926, median: 0.00013623064142285774, min: 0, max: 0.20056173509493253}
preys: {mean: 0.14888888888888888, sd: 0.39208325000176586, median: 0, min: 0, max: 2}
bootstrap: {mean: 0.0020940087714455733, sd: 0.0025385350707835437, median: 0.0011041687350745954, min: 0, max: 0.015384419993680924}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 3.798550844360065e-05, sd: 7.128397664866908e-05, median: 0, min: 0, max: 0.0003079561488953217}
    preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
    bootstrap: {mean: 0.00018992754221800322, sd: 0.0003564198832433451, median: 0, min: 0, max: 0.0015397807444766085}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.008181321869373094, sd: 0.03962987430405178, median: 0.00013968443692839863, min: 0, max: 0.20056173509493253}
    preys: {mean: 0.04, sd: 0.1979486637221575, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0009066093468654695, sd: 0.0010383329692151856, median: 0.0006984221846419933, min: 0, max: 0.004287207875173515}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.020262486693605877, sd: 0.06065657447677419, median: 0.0001896669133536849, min: 0, max: 0.20055556259184198}
    preys: {mean: 0.1, sd: 0.303045763365663, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0013124334680294108, sd: 0.0011899412786030965, median: 0.0009483345667684246, min: 0, max: 0.006006565446058804}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.012084514377137558, sd: 0.03285596450028775, median: 6.223981132007797e-05, min: 0, max: 0.10056299297464426}
    preys: {mean: 0.12, sd: 0.32826072265931605, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0008451437713755732, sd: 0.0009647979876222976, median: 0.0005741697651387482, min: 0, max: 0.00562992974644262}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.008127522484988882, sd: 0.027428767887975426, median: 0.00010071860833973776, min: 0, max: 0.10066151626276523}
    preys: {mean: 0.08, sd: 0.2740475156178699, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.001275224849888866, sd: 0.0012574593787607262, median: 0.0009052728815645997, min: 0, max: 0.006615162627652222}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.022295148203838485, sd: 0.0465286842522397, median: 0.0002824858634876096, min: 5.792108026465658e-06, max: 0.20046432638893127}
    preys: {mean: 0.22, sd: 0.4646701704940173, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.00295148203838481, sd: 0.0020342613347389756, median: 0.002516927360931045, min: 5.7921080264656585e-05, max: 0.01023670128360088}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.002060536383797005, sd: 0.00990917833955459, median: 3.990455857992177e-05, min: 0, max: 0.05015911884617894}
    preys: {mean: 0.04, sd: 0.1979486637221575, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.001210727675940099, sd: 0.0012447672885169995, median: 0.0007980911715984355, min: 0, max: 0.005460255554348604}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.010165613452503395, sd: 0.02260616682759162, median: 0.00016614709343912775, min: 1.6574558030622136e-06, max: 0.10023488031366837}
    preys: {mean: 0.2, sd: 0.4517539514526255, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.0033122690500679767, sd: 0.0023257472680354254, median: 0.0029353445014453326, min: 3.314911606124427e-05, max: 0.010613144869014598}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.027342113060011993, sd: 0.03232187061226527, median: 0.0004655611586488756, min: 7.67663866046893e-05, max: 0.10059770676191622}
    preys: {mean: 0.54, sd: 0.6455499158682859, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.006842261200239936, sd: 0.0029522292553674752, median: 0.006610492139551759, min: 0.0015353277320937862, max: 0.015384419993680924}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
