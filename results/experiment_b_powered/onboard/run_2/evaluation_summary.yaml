# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.013000995310584004, sd: 0.04046791729375167, median: 0.000264817158801475, min: 0, max: 0.30079441086414943}
preys: {mean: 0.15777777777777777, sd: 0.4667037847153782, median: 0, min: 0, max: 3}
bootstrap: {mean: 0.003985165856502075, sd: 0.00429099776477849, median: 0.0024127285517152094, min: 0, max: 0.023758251868208055}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 9.271092288734302e-05, sd: 0.00015973103985854022, median: 3.2350041702549156e-05, min: 0, max: 0.0009162574225846144}
    preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
    bootstrap: {mean: 0.0004635546144367152, sd: 0.0007986551992927016, median: 0.00016175020851274575, min: 0, max: 0.004581287112923072}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.01628992981816027, sd: 0.05483513162555347, median: 0.00025027669048059096, min: 0, max: 0.20056369350057004}
    preys: {mean: 0.08, sd: 0.27404751561786983, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0014496490908013663, sd: 0.0012446122720832864, median: 0.0011754977187346176, min: 0, max: 0.004727798283310273}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.02455408833388384, sd: 0.06562371130731598, median: 0.0005354482268567192, min: 0, max: 0.20095592779616617}
    preys: {mean: 0.12, sd: 0.3282607226593161, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0027704416694191284, sd: 0.0017905309904013417, median: 0.0024185924081743795, min: 0, max: 0.007944610298216793}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.002109917835174516, sd: 0.014206083019116822, median: 8.42952685754169e-05, min: 0, max: 0.10055109321260063}
    preys: {mean: 0.02, sd: 0.14142135623730948, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0010991783517451642, sd: 0.0010990413918655264, median: 0.0008429526857541691, min: 0, max: 0.005510932126006374}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.00427438940680152, sd: 0.019811508759301877, median: 0.0002246902931992444, min: 0, max: 0.10054635891717693}
    preys: {mean: 0.04, sd: 0.19794866372215747, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0027438940680152095, sd: 0.0021541543686818916, median: 0.002202131934266882, min: 0, max: 0.009300454279239213}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.02064186546528707, sd: 0.05721273210769268, median: 0.0006585094701300534, min: 5.778311350583396e-05, max: 0.30079441086414943}
    preys: {mean: 0.2, sd: 0.5714285714285713, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.006418654652870748, sd: 0.003451122190089301, median: 0.006193799574619659, min: 0.0005778311350583396, max: 0.016700207115529116}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.006129962957463958, sd: 0.01932432328088768, median: 0.00010660760719523656, min: 0, max: 0.10032919940683074}
    preys: {mean: 0.12, sd: 0.3854496446637727, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.002599259149279124, sd: 0.0022706105579811385, median: 0.0019832029597267584, min: 0, max: 0.008890545366298434}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.011318740369021226, sd: 0.020907878914253736, median: 0.00037471432668454525, min: 3.541934939309283e-05, max: 0.05056542319841153}
    preys: {mean: 0.22, sd: 0.4184519575964804, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.00637480738042454, sd: 0.003371620629381456, median: 0.005904184329338131, min: 0.0007083869878618565, max: 0.015363095070792787}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.03159735268657633, sd: 0.045112712776646066, median: 0.0007572389486186076, min: 0.00014861399659315462, max: 0.15097155353847186}
    preys: {mean: 0.62, sd: 0.901019830355513, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.01194705373152665, sd: 0.0044428111566208, median: 0.011684616877393196, min: 0.0029722799318630923, max: 0.023758251868208055}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
