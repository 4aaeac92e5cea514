# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.07559672683461686, sd: 0.08479048041262102, median: 0.05268172886570047, min: 0.00011668594579438492, max: 0.40587931756138207}
preys: {mean: 0.8711111111111111, sd: 1.0537074692883004, median: 1, min: 0, max: 6}
bootstrap: {mean: 0.04909024733864869, sd: 0.0323221909559695, median: 0.03740491140837482, min: 0.0011668594579438492, max: 0.13493204024205332}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.054874854713682135, sd: 0.08871389509353102, median: 0.0034776598165760196, min: 0.0003636659905717983, max: 0.2044025749053497}
    preys: {mean: 0.26, sd: 0.443087497693452, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.014374273568410771, sd: 0.005641284007920656, median: 0.013375692202785835, min: 0.0018183299528589914, max: 0.026434233793914495}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.07286134533572303, sd: 0.11159877376192814, median: 0.005595544456457787, min: 0.0017435837160483278, max: 0.40566301774161573}
    preys: {mean: 0.34, sd: 0.5573259772323189, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.024306726678615206, sd: 0.006385825418179921, median: 0.025090602357809404, min: 0.00871791858024164, max: 0.0361010632102361}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.0824957709002804, sd: 0.11333693783514724, median: 0.0071243753287721, min: 0.0038748474279712056, max: 0.40587931756138207}
    preys: {mean: 0.38, sd: 0.5674864018868913, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.032478854501402046, sd: 0.004447729995212462, median: 0.03384931926138316, min: 0.01937423713985603, max: 0.038530453292363445}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.04448294179544027, sd: 0.05406834574023173, median: 0.003475241337622343, min: 0.00011668594579438492, max: 0.20362184325361482}
    preys: {mean: 0.42, sd: 0.5379477252503635, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.024829417954402792, sd: 0.010591945829591796, median: 0.02424149655002173, min: 0.0011668594579438492, max: 0.05441926810941358}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.07266393380945982, sd: 0.08194390125707193, median: 0.006615485616758718, min: 0.002561774228721195, max: 0.3050609149050721}
    preys: {mean: 0.68, sd: 0.8191583535332257, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.046639338094598415, sd: 0.010441885426076393, median: 0.04642220587139792, min: 0.024057837217957016, max: 0.06794662152506566}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.10006502838889211, sd: 0.09347720598528446, median: 0.10570537344243362, min: 0.004934369598979303, max: 0.306714071274755}
    preys: {mean: 0.94, sd: 0.9348141799418793, median: 1, min: 0, max: 3}
    bootstrap: {mean: 0.06065028388892111, sd: 0.00684146616929731, median: 0.06234703542096345, min: 0.04312477075098392, max: 0.07205307156833005}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.041026413341788796, sd: 0.03408111732147452, median: 0.0516066749172809, min: 0.0007542570657991458, max: 0.10245673360546284}
    preys: {mean: 0.78, sd: 0.6788345354580982, median: 1, min: 0, max: 2}
    bootstrap: {mean: 0.04052826683577584, sd: 0.015206438197796894, median: 0.0388681302432036, min: 0.015085141315982915, max: 0.07986061740370665}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.09914839875456667, sd: 0.05816529714472952, median: 0.10371266636221288, min: 0.0039001446324382362, max: 0.204561687212714}
    preys: {mean: 1.9, sd: 1.164964745021435, median: 2, min: 0, max: 4}
    bootstrap: {mean: 0.0829679750913336, sd: 0.01714160286924627, median: 0.08011398751867839, min: 0.047061658749967386, max: 0.11380328049752257}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.11275185447171893, sd: 0.06702205133884086, median: 0.10567302158445746, min: 0.005194637697512773, max: 0.3047097841262517}
    preys: {mean: 2.14, sd: 1.3402710660953043, median: 2, min: 0, max: 6}
    bootstrap: {mean: 0.11503708943437806, sd: 0.011077866894620085, median: 0.11696919924296957, min: 0.08643988935154698, max: 0.13493204024205332}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
