# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.010409354637533312, sd: 0.031460724391077825, median: 5.4824300318556646e-05, min: 0, max: 0.20004295929741284}
preys: {mean: 0.14666666666666667, sd: 0.428183088454351, median: 0, min: 0, max: 3}
bootstrap: {mean: 0.0009203597582884968, sd: 0.001218253173849448, median: 0.0003935500302859258, min: 0, max: 0.010414790634849295}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 3.64138897908505e-05, sd: 6.463985922739284e-05, median: 1.1433543805232633e-05, min: 0, max: 0.00038265370767095254}
    preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
    bootstrap: {mean: 0.0001820694489542525, sd: 0.00032319929613696416, median: 5.716771902616316e-05, min: 0, max: 0.0019132685383547628}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.004036191039543307, sd: 0.028279379076821914, median: 3.257787302557145e-05, min: 0, max: 0.20000219151728063}
    preys: {mean: 0.02, sd: 0.1414213562373094, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.00018095519771653328, sd: 0.00014388286070976137, median: 0.0001555773986705833, min: 0, max: 0.0006724134381185314}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.012125425553323705, sd: 0.047956725382690434, median: 8.690825789495987e-05, min: 0, max: 0.20004295929741284}
    preys: {mean: 0.06, sd: 0.23989793748209526, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0006271277666185411, sd: 0.0007123692702102698, median: 0.0003656448563842967, min: 0, max: 0.0030817029095610376}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.012032288029003316, sd: 0.03281604481041814, median: 1.6563052031187746e-05, min: 0, max: 0.1000124027217523}
    preys: {mean: 0.12, sd: 0.328260722659316, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0003228802900331673, sd: 0.00048166614612280353, median: 0.00011674284417625764, min: 0, max: 0.001917267572814196}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.008059614070886505, sd: 0.02740697558851191, median: 5.1748302245623894e-05, min: 0, max: 0.10017372616151902}
    preys: {mean: 0.08, sd: 0.27404751561786983, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0005961407088650573, sd: 0.0006062566754163202, median: 0.0004151156136411955, min: 0, max: 0.0030803000982202264}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.010151111869263176, sd: 0.030286067163913397, median: 0.00013867239963502402, min: 6.3250693198887375e-06, max: 0.10014292388298443}
    preys: {mean: 0.1, sd: 0.3030457633656631, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.001511118692631764, sd: 0.0011728166319731604, median: 0.0012634901497545136, min: 6.325069319888738e-05, max: 0.004425959195779844}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.005033004288512435, sd: 0.015147999484441857, median: 1.9343412223739987e-05, min: 0, max: 0.05007623876612325}
    preys: {mean: 0.1, sd: 0.303045763365663, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0006600857702487252, sd: 0.000736404366236359, median: 0.0003033780413369472, min: 0, max: 0.0029658330743983084}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.012066885329632902, sd: 0.02956167328350599, median: 6.750476512075585e-05, min: 5.951697907336992e-06, max: 0.1500332478104273}
    preys: {mean: 0.24, sd: 0.5910903104450633, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.0013377065926580358, sd: 0.0010504760480477616, median: 0.0010623208249531154, min: 0.00011903395814673984, max: 0.00493235267911492}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.030143257667843527, sd: 0.03910336307562075, median: 0.0003453305257362241, min: 2.6534393758071627e-05, max: 0.1501690406267751}
    preys: {mean: 0.6, sd: 0.7824607964359515, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.002865153356870389, sd: 0.0017917522243419324, median: 0.002384751033734686, min: 0.00033651623983200937, max: 0.010414790634849295}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
