# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.013792548783288778, sd: 0.03742937703052511, median: 0.00018557067345983274, min: 0, max: 0.20107422431390357}
preys: {mean: 0.17555555555555555, sd: 0.45543271259762774, median: 0, min: 0, max: 3}
bootstrap: {mean: 0.002880699531622306, sd: 0.0034234536242600676, median: 0.001615727761072556, min: 0, max: 0.022375375621356594}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.008064841232779675, sd: 0.03961361612236824, median: 1.6435735659637165e-05, min: 0, max: 0.2003011144650438}
    preys: {mean: 0.04, sd: 0.19794866372215753, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.00032420616389837334, sd: 0.0005113804962674481, median: 8.217867829818585e-05, min: 0, max: 0.0019956087135968737}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.008223175763394992, sd: 0.0395918948459758, median: 0.00013955305271341162, min: 0, max: 0.20038187126629498}
    preys: {mean: 0.04, sd: 0.19794866372215744, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0011158788169749662, sd: 0.0015343843039496438, median: 0.0005718768387272838, min: 0, max: 0.006608213993261105}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.012382616974679201, sd: 0.04805007992732421, median: 0.00030564964516122963, min: 0, max: 0.20107422431390357}
    preys: {mean: 0.06, sd: 0.2398979374820953, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0019130848733959777, sd: 0.001553877440280737, median: 0.0015102594222915029, min: 0, max: 0.006341414749691391}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.006069722357149903, sd: 0.024003766040925373, median: 4.5984814506261895e-05, min: 0, max: 0.10022749408986693}
    preys: {mean: 0.06, sd: 0.23989793748209529, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0006972235714990273, sd: 0.0007539361602628333, median: 0.00045984814506261893, min: 0, max: 0.00276720303599216}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.014216190477818502, sd: 0.04047285158445057, median: 0.00019209527185177518, min: 7.109995833670578e-06, max: 0.20037622192891535}
    preys: {mean: 0.14, sd: 0.4045657788144656, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.002161904778185004, sd: 0.0018064081101201125, median: 0.0017227319470691023, min: 7.109995833670579e-05, max: 0.008591913894836316}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.024381384729488538, sd: 0.04318917900508858, median: 0.0004042481694165941, min: 3.697912952060127e-05, max: 0.10092018892933581}
    preys: {mean: 0.24, sd: 0.43141911058689997, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0038138472948854125, sd: 0.0023463760464002637, median: 0.003587311883135526, min: 0.0003697912952060127, max: 0.009201889293358016}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.005094094473921871, sd: 0.018220480341156017, median: 7.50029171129066e-05, min: 0, max: 0.10005010711231455}
    preys: {mean: 0.1, sd: 0.3642156795423417, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.0018818894784374234, sd: 0.001843758508613387, median: 0.0012652094127523716, min: 0, max: 0.007880529898840501}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.01925793138599934, sd: 0.031822635853697295, median: 0.0002582442860883299, min: 2.7060962553388715e-05, max: 0.15029656022392787}
    preys: {mean: 0.38, sd: 0.635353027369631, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.005158627719986723, sd: 0.0038050352510729255, median: 0.004466992174427361, min: 0.0005412192510677743, max: 0.022375375621356594}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.0264429816543669, sd: 0.03813115926869885, median: 0.0005717313128715421, min: 0.00015046502362120497, max: 0.15044273528740723}
    preys: {mean: 0.52, sd: 0.7623808036643617, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.008859633087337835, sd: 0.003908381032942034, median: 0.008719512650190608, min: 0.002232700470758371, max: 0.020305348161862687}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
