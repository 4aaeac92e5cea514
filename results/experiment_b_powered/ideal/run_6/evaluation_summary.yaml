# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.04011937015336577, sd: 0.0676063773191357, median: 0.005742179303552327, min: 0, max: 0.40699669410742273}
preys: {mean: 0.4111111111111111, sd: 0.7446086017562897, median: 0, min: 0, max: 5}
bootstrap: {mean: 0.04246379558364028, sd: 0.03680669994355837, median: 0.03284938175119216, min: 0, max: 0.14180198815425393}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.02669869334277354, sd: 0.06584039072216494, median: 0.00314466578342593, min: 0, max: 0.20667196480368988}
    preys: {mean: 0.12, sd: 0.328260722659316, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.013493466713867707, sd: 0.009520357750736782, median: 0.01301222687204804, min: 0, max: 0.03335982401844938}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.044796661280340454, sd: 0.09049534901090331, median: 0.005668365204859706, min: 0.0003610149603077983, max: 0.405400863608531}
    preys: {mean: 0.2, sd: 0.4517539514526256, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.0239833064017024, sd: 0.008552708281810888, median: 0.02629053867886437, min: 0.0018050748015389915, max: 0.03748334304690508}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.058144175503339876, sd: 0.09727294304545674, median: 0.0066495022038217805, min: 0.0032546098804660797, max: 0.40699669410742273}
    preys: {mean: 0.26, sd: 0.4869731585445517, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.030720877516699375, sd: 0.004809401785225427, median: 0.03207615029847799, min: 0.0162730494023304, max: 0.03816498468731798}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.013467931999619534, sd: 0.03354957402006378, median: 0.0003628177191109622, min: 0, max: 0.10543380490678218}
    preys: {mean: 0.12, sd: 0.32826072265931616, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.014679319996195312, sd: 0.020561683519042473, median: 0.003628177191109622, min: 0, max: 0.06696884023709081}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.05225441390263172, sd: 0.06829337926006669, median: 0.005878980636431585, min: 9.17679881885143e-06, max: 0.20688186168813488}
    preys: {mean: 0.48, sd: 0.677329690921697, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.04254413902631721, sd: 0.020601457384241163, median: 0.04623639322716907, min: 9.176798818851431e-05, max: 0.07141301773642592}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.05374960564337555, sd: 0.06769323193848413, median: 0.006766012268132388, min: 0.0016064723385894098, max: 0.20637603150314915}
    preys: {mean: 0.48, sd: 0.6773296909216968, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.05749605643375558, sd: 0.011697306913252012, median: 0.06098569576193756, min: 0.016064723385894097, max: 0.07166356280546667}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.017861240931479304, sd: 0.02679336417447786, median: 0.0003587479916501464, min: 0, max: 0.10381886841993855}
    preys: {mean: 0.32, sd: 0.5126959555693245, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.03722481862958607, sd: 0.0409522565530015, median: 0.007174959833002929, min: 0, max: 0.11408966948887525}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.030944594979332156, sd: 0.04291006607020542, median: 0.004877799630894226, min: 0, max: 0.15519471126641454}
    preys: {mean: 0.56, sd: 0.8369039151929607, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.058891899586643114, sd: 0.045327605092115975, median: 0.0743746356605137, min: 0, max: 0.12565004666526716}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.06315701379739978, sd: 0.06503134731732439, median: 0.05473870318004061, min: 7.740615782031424e-05, max: 0.2536434086672173}
    preys: {mean: 1.16, sd: 1.299293371531665, median: 1, min: 0, max: 5}
    bootstrap: {mean: 0.10314027594799548, sd: 0.03297044493341278, median: 0.11335977070761555, min: 0.0015481231564062848, max: 0.14180198815425393}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
