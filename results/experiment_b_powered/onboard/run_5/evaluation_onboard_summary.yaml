# post-evaluation of runs/campaigns/experiment_b_powered/onboard/run_5/best.txt
config: "configs/predator_prey/onboard.yaml"
trial_steps: 5000
samples: 900
failed: 0
fitness: {mean: 0.03938616246064661, sd: 0.06752025825729108, median: 0.0011333447602599395, min: 0, max: 0.6020770866783134}
preys: {mean: 0.4911111111111111, sd: 0.8482979680457452, median: 0, min: 0, max: 6}
bootstrap: {mean: 0.011157420931536634, sd: 0.010614634962172369, median: 0.007560169918852555, min: 0, max: 0.055165487725790774}
robots: {mean: 11.666666666666666, sd: 6.239563031960752, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3016664144560424, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 100
    fitness: {mean: 0.010406308005438363, sd: 0.04388667214303658, median: 0.0002815280497674196, min: 0, max: 0.20101449373715422}
    preys: {mean: 0.05, sd: 0.21904291355759023, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.002031540027191825, sd: 0.001851503004968788, median: 0.001407640248837098, min: 0, max: 0.010016839378032969}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 100
    fitness: {mean: 0.02278725323754352, sd: 0.06294101904576037, median: 0.0007473707984059458, min: 7.395274045573442e-05, max: 0.20182552766577905}
    preys: {mean: 0.11, sd: 0.3144660377352203, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.003936266187717671, sd: 0.0023210066198651796, median: 0.0033575831475191045, min: 0.0003697637022786721, max: 0.010714666231967283}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 100
    fitness: {mean: 0.06555004390162418, sd: 0.10966864581969936, median: 0.0018222722285949591, min: 0.0006072460221346897, max: 0.6020770866783134}
    preys: {mean: 0.32, sd: 0.548275533473873, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.007750219508120886, sd: 0.0035553408136947953, median: 0.00707309771836501, min: 0.0017200073771139988, max: 0.02034628895319751}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 100
    fitness: {mean: 0.012348057806326458, sd: 0.0356694634358085, median: 0.0002884241761669606, min: 3.194802850454091e-08, max: 0.20042027647139188}
    preys: {mean: 0.12, sd: 0.3561863092100635, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.003480578063264537, sd: 0.0025245780928400325, median: 0.0028056479387825266, min: 3.194802850454091e-07, max: 0.011548075087963763}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 100
    fitness: {mean: 0.03389129094040898, sd: 0.05140130523359873, median: 0.0010325007388355249, min: 0.00017651670800748629, max: 0.20143018051469758}
    preys: {mean: 0.33, sd: 0.5135536717202722, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.008912909404089694, sd: 0.0038386876415237216, median: 0.008272253273991243, min: 0.001765167080074863, max: 0.019996306013511995}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 100
    fitness: {mean: 0.06255448898961113, sd: 0.08048214222165434, median: 0.0019992672423017983, min: 0.00041532300691124815, max: 0.4021570457614182}
    preys: {mean: 0.61, sd: 0.8027100562117275, median: 0, min: 0, max: 4}
    bootstrap: {mean: 0.015544889896111252, sd: 0.005435390001966143, median: 0.014814700295923366, min: 0.004153230069112481, max: 0.03280464378496658}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 100
    fitness: {mean: 0.02036943500413935, sd: 0.030190617984480257, median: 0.00048723887804062634, min: 2.6845206828462056e-05, max: 0.10101504499159271}
    preys: {mean: 0.4, sd: 0.6030226891555273, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.007388700082787017, sd: 0.0041573082228864135, median: 0.006754969200619699, min: 0.0005369041365692411, max: 0.020968727675446032}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 100
    fitness: {mean: 0.04387188243474341, sd: 0.046637982750984824, median: 0.05059237289121288, min: 0.00025809333353825554, max: 0.20154834406257338}
    preys: {mean: 0.86, sd: 0.9322504540577649, median: 1, min: 0, max: 4}
    bootstrap: {mean: 0.017437648694868232, sd: 0.006359362227401079, median: 0.017379162880736848, min: 0.0031876832575832557, max: 0.03439017935637512}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 100
    fitness: {mean: 0.08269670182598393, sd: 0.06779754364260533, median: 0.05233177485861074, min: 0.0008686449367764438, max: 0.3018116736769083}
    preys: {mean: 1.62, sd: 1.354230184990496, median: 1, min: 0, max: 6}
    bootstrap: {mean: 0.033934036519678586, sd: 0.009084172563035451, median: 0.03379442193045861, min: 0.017372898735528875, max: 0.055165487725790774}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
