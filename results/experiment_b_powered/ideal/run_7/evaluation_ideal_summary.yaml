# post-evaluation of runs/campaigns/experiment_b_powered/ideal/run_7/best.txt
config: "configs/predator_prey/ideal.yaml"
trial_steps: 5000
samples: 900
failed: 0
fitness: {mean: 0.46299160968807956, sd: 0.24794398931626682, median: 0.42925509249627647, min: 0.00645284656716872, max: 1.8380982533309846}
preys: {mean: 5.262222222222222, sd: 4.150145816159952, median: 4, min: 0, max: 21}
bootstrap: {mean: 0.28290286794115715, sd: 0.1557655104360745, median: 0.24718901307257965, min: 0.0322642328358436, max: 0.680261618877149}
robots: {mean: 11.666666666666666, sd: 6.239563031960752, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3016664144560424, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 100
    fitness: {mean: 0.3665841826011968, sd: 0.2246552268350833, median: 0.41342780935713075, min: 0.00645284656716872, max: 1.011059146562601}
    preys: {mean: 1.73, sd: 1.1268531314230708, median: 2, min: 0, max: 5}
    bootstrap: {mean: 0.10292091300598365, sd: 0.022533194953066417, median: 0.10519209632772514, min: 0.0322642328358436, max: 0.1421842449698347}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 100
    fitness: {mean: 0.483458832178977, sd: 0.27454981478766893, median: 0.43446867732180305, min: 0.02763266132306056, max: 1.4324621984556074}
    preys: {mean: 2.26, sd: 1.3752502068035226, median: 2, min: 0, max: 7}
    bootstrap: {mean: 0.15729416089488535, sd: 0.01984889187174226, median: 0.16150057898770317, min: 0.10316525658805109, max: 0.19164063768332215}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 100
    fitness: {mean: 0.42495761939684845, sd: 0.359697552326669, median: 0.4350524700936823, min: 0.03575973451582383, max: 1.8380982533309846}
    preys: {mean: 1.94, sd: 1.8024674446127704, median: 2, min: 0, max: 9}
    bootstrap: {mean: 0.18478809698424165, sd: 0.011998465606776245, median: 0.1884754638089637, min: 0.1361550977272835, max: 0.2008748347310076}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 100
    fitness: {mean: 0.33128017318632347, sd: 0.1574190962390993, median: 0.3174071232931722, min: 0.01893795413485292, max: 0.9172419689794016}
    preys: {mean: 3.15, sd: 1.5787413475374117, median: 3, min: 0, max: 9}
    bootstrap: {mean: 0.1628017318632352, sd: 0.023458552037535225, median: 0.16262316842793262, min: 0.08652992170663094, max: 0.21431099467331224}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 100
    fitness: {mean: 0.5461365441896994, sd: 0.19252383187430858, median: 0.5261395622071188, min: 0.12923529363828168, max: 1.220736980587686}
    preys: {mean: 5.19, sd: 1.9316345723796002, median: 5, min: 1, max: 12}
    bootstrap: {mean: 0.2713654418969943, sd: 0.030454312255015745, median: 0.27722430835282436, min: 0.1771597778051215, max: 0.3366311508810762}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 100
    fitness: {mean: 0.5533187245968245, sd: 0.24897650863543763, median: 0.5341813802031985, min: 0.030892889704463293, max: 1.2326697273882}
    preys: {mean: 5.19, sd: 2.49320288104691, median: 5, min: 0, max: 12}
    bootstrap: {mean: 0.3431872459682465, sd: 0.01987255300785896, median: 0.3441641998770656, min: 0.2891287953024967, max: 0.3813763243672949}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 100
    fitness: {mean: 0.2840928640491764, sd: 0.08513016259623948, median: 0.2641476172708346, min: 0.11289937418902611, max: 0.5644238260618272}
    preys: {mean: 5.42, sd: 1.7125797187078013, median: 5, min: 2, max: 11}
    bootstrap: {mean: 0.2618572809835259, sd: 0.03574464006704883, median: 0.263519644575351, min: 0.17618165876896535, max: 0.35355614499008037}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 100
    fitness: {mean: 0.4968819933851226, sd: 0.12548026140373295, median: 0.47591316023010477, min: 0.2270702139595541, max: 0.824151253435143}
    preys: {mean: 9.48, sd: 2.5165312024549364, median: 9, min: 4, max: 16}
    bootstrap: {mean: 0.4576398677024538, sd: 0.042617613790124784, median: 0.4568886358939238, min: 0.34563017742687197, max: 0.5539363169839534}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 100
    fitness: {mean: 0.6802135536085424, sd: 0.17614108654487878, median: 0.6798775955948004, min: 0.33013379826994704, max: 1.078831409985476}
    preys: {mean: 13, sd: 3.5276684147527875, median: 13, min: 6, max: 21}
    bootstrap: {mean: 0.6042710721708466, sd: 0.04413716973850348, median: 0.6103419462393889, min: 0.4585696079756827, max: 0.680261618877149}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
