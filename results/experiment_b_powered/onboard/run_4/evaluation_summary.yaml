# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.011248950994891116, sd: 0.03529275144378579, median: 8.873515167468889e-05, min: 0, max: 0.20028864152867815}
preys: {mean: 0.13333333333333333, sd: 0.39484427874080225, median: 0, min: 0, max: 3}
bootstrap: {mean: 0.0016495930570124754, sd: 0.0021885373438824923, median: 0.0006493654763004291, min: 0, max: 0.013950755675972917}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 3.844302162619587e-05, sd: 8.957713609401258e-05, median: 1.3620846365485656e-05, min: 0, max: 0.0005284550022240865}
    preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
    bootstrap: {mean: 0.0001922151081309794, sd: 0.00044788568047006286, median: 6.810423182742828e-05, min: 0, max: 0.0026422750111204326}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.01611396277272146, sd: 0.054797430187878735, median: 3.06793201851741e-05, min: 0, max: 0.20028864152867815}
    preys: {mean: 0.08, sd: 0.2740475156178698, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0005698138636073091, sd: 0.0010210112683490564, median: 0.00010171621647639996, min: 0, max: 0.004546068520628563}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.01625111387268534, sd: 0.05474184576412373, median: 0.00019512303119708702, min: 1.482645167704078e-05, max: 0.20003521307367927}
    preys: {mean: 0.08, sd: 0.2740475156178699, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0012555693634266859, sd: 0.001337801496382177, median: 0.0007775930043075105, min: 7.41322583852039e-05, max: 0.005306680015295426}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.004059934910193509, sd: 0.019789268370750117, median: 1.5340945158549715e-05, min: 0, max: 0.10005507613274381}
    preys: {mean: 0.04, sd: 0.1979486637221575, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0005993491019351038, sd: 0.0009270630978081175, median: 0.00015045817236607979, min: 0, max: 0.0035218127142571994}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.008126361316164794, sd: 0.027397455147683995, median: 9.05211264255018e-05, min: 0, max: 0.1003257009754001}
    preys: {mean: 0.08, sd: 0.2740475156178697, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.001263613161647915, sd: 0.0012994456514770856, median: 0.0005891194904850888, min: 0, max: 0.004098791775792048}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.020204908429821315, sd: 0.04040271055964962, median: 0.00024036339511845648, min: 1.5863720294551e-05, max: 0.10055586201247428}
    preys: {mean: 0.2, sd: 0.4040610178208843, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0020490842982130958, sd: 0.0016185908557216264, median: 0.001840626091309922, min: 8.976381840727171e-05, max: 0.006806691561982538}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.004062267704606617, sd: 0.013691991963151077, median: 4.014843721797915e-05, min: 0, max: 0.050078015945704546}
    preys: {mean: 0.08, sd: 0.2740475156178697, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0012453540921323345, sd: 0.001620986998865046, median: 0.0005594747909341745, min: 0, max: 0.007265911458076087}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.011115934808943856, sd: 0.025315463457355053, median: 0.00014333318438377717, min: 2.3816677004925096e-06, max: 0.10012355059479279}
    preys: {mean: 0.22, sd: 0.5066899385990918, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.002318696178877047, sd: 0.0019828464629968495, median: 0.0021108024187345307, min: 4.763335400985019e-05, max: 0.007247104509765736}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.021267632117257088, sd: 0.03651809333298825, median: 0.0003543399203319956, min: 4.075292778892443e-05, max: 0.15019945282179775}
    preys: {mean: 0.42, sd: 0.7309485031694879, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.005352642345141817, sd: 0.0030915239888526075, median: 0.00511266505977875, min: 0.00031456313728359597, max: 0.013950755675972917}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
