# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.046797968106861626, sd: 0.06944327989377594, median: 0.0055558702829242804, min: 0.0004040938024367275, max: 0.40494964757252083}
preys: {mean: 0.5066666666666667, sd: 0.8125957199056049, median: 0, min: 0, max: 5}
bootstrap: {mean: 0.04322251557032919, sd: 0.029583954062989838, median: 0.03393396526241052, min: 0.004040938024367275, max: 0.1298994000797384}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.03864847209372015, sd: 0.07755925008932282, median: 0.0031047335618649696, min: 0.0008256529349713578, max: 0.20360863863684747}
    preys: {mean: 0.18, sd: 0.38808793449160356, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.013242360468600773, sd: 0.004358811827189178, median: 0.013722762837589893, min: 0.004128264674856789, max: 0.02405634853704634}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.056395821118435094, sd: 0.10538546448098794, median: 0.004847491179442784, min: 0.0013453952652158485, max: 0.40494964757252083}
    preys: {mean: 0.26, sd: 0.5272183453498839, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.02197910559217554, sd: 0.0050780461124813586, median: 0.021546950298317942, min: 0.0067269763260792426, max: 0.034320769376393605}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.04630680658580763, sd: 0.08067546150398308, median: 0.006670829147160219, min: 0.004471264399883631, max: 0.20693293814039332}
    preys: {mean: 0.2, sd: 0.4040610178208843, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.03153403292903817, sd: 0.003942242796032634, median: 0.03234128770262917, min: 0.022356321999418158, max: 0.03823839314879959}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.025873299297085442, sd: 0.04750274727545332, median: 0.0020488108951567277, min: 0.0004040938024367275, max: 0.201167263686943}
    preys: {mean: 0.24, sd: 0.4763809143009449, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.018732992970854435, sd: 0.008281361631055993, median: 0.017339237840779086, min: 0.004040938024367275, max: 0.04255244466490119}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.04986527188996773, sd: 0.05420707070733449, median: 0.0050007054749691545, min: 0.002183496116461411, max: 0.20339373876922365}
    preys: {mean: 0.46, sd: 0.5424810727442153, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.03865271889967721, sd: 0.00902063305423925, median: 0.03928345055698525, min: 0.021143831356678786, max: 0.05621372242299708}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.059697941026215603, sd: 0.07331432368939138, median: 0.0062557811716672275, min: 0.00464170162978805, max: 0.20696244851759055}
    preys: {mean: 0.54, sd: 0.7342912729083655, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.05697941026215622, sd: 0.00634273607970294, median: 0.05666799790429282, min: 0.0444908069695382, max: 0.06962448517590539}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.023811360345260938, sd: 0.032272345677857944, median: 0.0023347426683623038, min: 0.0005313124208431766, max: 0.15091346069247838}
    preys: {mean: 0.44, sd: 0.6439672954048369, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.036227206905218585, sd: 0.017552089434032345, median: 0.03330155415906014, min: 0.010626248416863533, max: 0.07626636145311202}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.04227591028606065, sd: 0.045633303475652524, median: 0.05234906014093456, min: 0.0013360034059536224, max: 0.15458294535857486}
    preys: {mean: 0.78, sd: 0.9100347604933136, median: 1, min: 0, max: 3}
    bootstrap: {mean: 0.06551820572121286, sd: 0.018252457342506967, median: 0.0621190976265682, min: 0.02672006811907245, max: 0.1111995685634119}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.07830683031920144, sd: 0.06710791785889081, median: 0.05598235973723906, min: 0.0036780736814481657, max: 0.2547630110390629}
    preys: {mean: 1.46, sd: 1.3433129925368725, median: 1, min: 0, max: 5}
    bootstrap: {mean: 0.10613660638402882, sd: 0.013727885497047546, median: 0.10921056526961113, min: 0.07356147362896331, max: 0.1298994000797384}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
