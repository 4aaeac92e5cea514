# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.02944811792117068, sd: 0.05484652554470367, median: 0.004510644293381268, min: 8.732847496091448e-06, max: 0.40377544657668485}
preys: {mean: 0.34, sd: 0.6887256234595885, median: 0, min: 0, max: 4}
bootstrap: {mean: 0.04006543028644983, sd: 0.028171663708302704, median: 0.03134521842374832, min: 4.366423748045724e-05, max: 0.1293780952809919}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.013988860529762089, sd: 0.04824095827196238, median: 0.002170861557130034, min: 8.732847496091448e-06, max: 0.20325489714419387}
    preys: {mean: 0.06, sd: 0.23989793748209529, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.009944302648810433, sd: 0.006251224425807224, median: 0.01085430778565017, min: 4.366423748045724e-05, max: 0.026233811321705262}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.01578722912343624, sd: 0.04782287411564632, median: 0.004123625169398758, min: 0.00039094150642250117, max: 0.2039428405188175}
    preys: {mean: 0.06, sd: 0.23989793748209529, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.018936145617181214, sd: 0.007105816631807366, median: 0.019396492231817265, min: 0.001954707532112506, max: 0.032851771853900244}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.02946172677806391, sd: 0.07684985555472225, median: 0.005742647616555745, min: 0.0024695098149105634, max: 0.40377544657668485}
    preys: {mean: 0.12, sd: 0.38544964466377274, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.027308633890319522, sd: 0.004798485465823368, median: 0.02797984349277661, min: 0.012347549074552816, max: 0.035548162108120604}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.015885582268314977, sd: 0.035109082921153376, median: 0.00190563830520465, min: 0.00029616486133176277, max: 0.10385577836674545}
    preys: {mean: 0.14, sd: 0.35050983275386544, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.018855822683149778, sd: 0.008645700344767693, median: 0.01722905279295551, min: 0.0029616486133176275, max: 0.042333418130379954}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.041767353696779405, sd: 0.06976712761364334, median: 0.004260696210289102, min: 0.0013960566773329433, max: 0.3033553646181359}
    preys: {mean: 0.38, sd: 0.6966391622992347, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.037673536967793936, sd: 0.009887174835301755, median: 0.03726029045764555, min: 0.013960566773329434, max: 0.05639294916648406}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.04149757471127977, sd: 0.056372271232512844, median: 0.006157833697385164, min: 0.003833796060790072, max: 0.2059764911419292}
    preys: {mean: 0.36, sd: 0.5627918743883488, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.05497574711279768, sd: 0.008036771302139362, median: 0.05626680514648664, min: 0.03347196636781891, max: 0.06605746556348477}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.010561655617332976, sd: 0.019406733510550146, median: 0.0016437550605952925, min: 0.00040149492639914394, max: 0.05264514796242241}
    preys: {mean: 0.18, sd: 0.38808793449160356, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.031233112346659535, sd: 0.009922026633935016, median: 0.030969869707113802, min: 0.008029898527982878, max: 0.053261034782992815}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.03211891109342737, sd: 0.03940799261583623, median: 0.003880722964656827, min: 0.0014862981153343665, max: 0.20420272593052297}
    preys: {mean: 0.58, sd: 0.7848046682754504, median: 0, min: 0, max: 4}
    bootstrap: {mean: 0.062378221868547516, sd: 0.01415745700402526, median: 0.060827901981044, min: 0.02972596230668733, max: 0.09874087655179761}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.06396416747213945, sd: 0.057661111997189, median: 0.05503759533032404, min: 0.00361555048912605, max: 0.20552177799514365}
    preys: {mean: 1.18, sd: 1.1551128578133458, median: 1, min: 0, max: 4}
    bootstrap: {mean: 0.09928334944278902, sd: 0.014788600538460706, median: 0.10149115576154724, min: 0.06897834580886177, max: 0.1293780952809919}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
