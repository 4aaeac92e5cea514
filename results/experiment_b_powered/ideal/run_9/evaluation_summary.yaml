# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.03212420762095978, sd: 0.05899138679000883, median: 0.004485762207944309, min: 0.0003882084913636695, max: 0.4049326436702124}
preys: {mean: 0.3377777777777778, sd: 0.6482077016276445, median: 0, min: 0, max: 5}
bootstrap: {mean: 0.039956258545768335, sd: 0.027354144794875686, median: 0.030918227107923107, min: 0.0033134831694536585, max: 0.12463557653189168}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.022180964832308015, sd: 0.07296685093281369, median: 0.0022846475648655665, min: 0.0006626966338907317, max: 0.4029404321732451}
    preys: {mean: 0.1, sd: 0.3642156795423417, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.010904824161540086, sd: 0.00467180535935393, median: 0.011215184804985323, min: 0.0033134831694536585, max: 0.0221855582060996}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.0281696426050395, sd: 0.06566589859950221, median: 0.004562194666280137, min: 0.0019155837304587705, max: 0.20643207510046588}
    preys: {mean: 0.12, sd: 0.32826072265931605, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.020848213025197525, sd: 0.005559562585111301, median: 0.021710705415745137, min: 0.007386643904845489, max: 0.032160375502329426}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.04967229007419774, sd: 0.0929628153620156, median: 0.005934928242352489, min: 0.003581399694610461, max: 0.4049326436702124}
    preys: {mean: 0.22, sd: 0.464670170494017, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.02836145037098866, sd: 0.0040559797303343316, median: 0.02801054340532145, min: 0.017906998473052306, max: 0.03583594599033568}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.015772546364988628, sd: 0.034884607144854377, median: 0.0018947608153145818, min: 0.0008568691654142693, max: 0.10197710649816365}
    preys: {mean: 0.14, sd: 0.35050983275386544, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.017725463649886267, sd: 0.007163148976014732, median: 0.015401030348983661, min: 0.008456421677623274, max: 0.03834569100566647}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.025449804516949653, sd: 0.04179075414136758, median: 0.003793678614946164, min: 0.0015984539139486903, max: 0.10427809021891958}
    preys: {mean: 0.22, sd: 0.41845195759648035, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.034498045169496595, sd: 0.00824277381590233, median: 0.033984241206413496, min: 0.015984539139486904, max: 0.052570265415074605}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.04701840733682845, sd: 0.06091690328270506, median: 0.005391376381499951, min: 0.0036389231483531146, max: 0.20561407642365653}
    preys: {mean: 0.42, sd: 0.6091144458665095, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.05018407336828457, sd: 0.006167697964729809, median: 0.050438145173096874, min: 0.03638923148353115, max: 0.06419469040355189}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.014671781338335506, sd: 0.022087144137997835, median: 0.002131938723311288, min: 0.0003882084913636695, max: 0.05213375294522475}
    preys: {mean: 0.26, sd: 0.443087497693452, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0334356267667102, sd: 0.014473467604205113, median: 0.03348824049676585, min: 0.00776416982727339, max: 0.06545438707626264}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.023348852773354675, sd: 0.028633766806652004, median: 0.0038644525716680068, min: 0.0018940711441207021, max: 0.10364624640396318}
    preys: {mean: 0.4, sd: 0.5714285714285715, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.06697705546709339, sd: 0.013545000852553384, median: 0.06801309058334254, min: 0.03788142288241404, max: 0.09284246352806746}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.0628335787466359, sd: 0.05744858203151845, median: 0.054867346689112514, min: 0.0035281082755000345, max: 0.2553940868098178}
    preys: {mean: 1.16, sd: 1.149267734921072, median: 1, min: 0, max: 5}
    bootstrap: {mean: 0.09667157493271762, sd: 0.012405472884975118, median: 0.09865092485213425, min: 0.07056216551000069, max: 0.12463557653189168}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
