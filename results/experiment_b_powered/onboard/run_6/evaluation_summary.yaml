# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.009283862572311515, sd: 0.03179202233822331, median: 0.00012950236044439239, min: 0, max: 0.20074985110269158}
preys: {mean: 0.12, sd: 0.3761248904085655, median: 0, min: 0, max: 2}
bootstrap: {mean: 0.0020274566693402533, sd: 0.0024208032259254047, median: 0.0011850076731910436, min: 0, max: 0.013774187376733466}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 8.721318194610375e-05, sd: 0.00013962587496638295, median: 7.639815886308151e-06, min: 0, max: 0.0007003996899050868}
    preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
    bootstrap: {mean: 0.00043606590973051864, sd: 0.0006981293748319146, median: 3.8199079431540756e-05, min: 0, max: 0.0035019984495254343}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.0001366058534956362, sd: 0.00021904872727590728, median: 9.928697893279588e-05, min: 0, max: 0.0013802549712240136}
    preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
    bootstrap: {mean: 0.000683029267478181, sd: 0.0010952436363795366, median: 0.0004964348946639794, min: 0, max: 0.006901274856120068}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.01228715433607526, sd: 0.04801878605678067, median: 0.00022666978285522892, min: 0, max: 0.20074985110269158}
    preys: {mean: 0.06, sd: 0.23989793748209529, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0014357716803763245, sd: 0.0011438926237130828, median: 0.00106351964538915, min: 0, max: 0.004569118890971877}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.002067711742971932, sd: 0.014149136244394617, median: 1.511209655902222e-05, min: 0, max: 0.10011271158246109}
    preys: {mean: 0.02, sd: 0.14142135623730942, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0006771174297193186, sd: 0.0011993184814676823, median: 0.0001511209655902222, min: 0, max: 0.0067565970006019625}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.01614656205388869, sd: 0.04218535905884261, median: 0.00014464078672901594, min: 0, max: 0.20013370833534383}
    preys: {mean: 0.16, sd: 0.42185208743523994, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.0014656205388868093, sd: 0.0010952215110924062, median: 0.0012652204645313089, min: 0, max: 0.0052486079958669815}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.020304081445064796, sd: 0.05349363706205774, median: 0.000318008640794652, min: 1.1788091579850184e-05, max: 0.2006819915564856}
    preys: {mean: 0.2, sd: 0.5345224838248487, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.0030408144506479627, sd: 0.0019898000173171294, median: 0.0027419257578468123, min: 0.00011788091579850184, max: 0.00747420881657791}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.0020737010346304156, sd: 0.009931747788939202, median: 4.644297177375501e-05, min: 0, max: 0.05041825358066976}
    preys: {mean: 0.04, sd: 0.19794866372215741, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0014740206926083126, sd: 0.0019133584208876106, median: 0.0009288594354751003, min: 0, max: 0.008365071613395073}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.007142751796116098, sd: 0.017566606698858473, median: 0.00013479628264130884, min: 0, max: 0.05057360969148652}
    preys: {mean: 0.14, sd: 0.35050983275386555, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0028550359223219308, sd: 0.002225102325247045, median: 0.0024897219322334322, min: 0, max: 0.011472193829730408}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.023308981706614645, sd: 0.032290780807325246, median: 0.00044609657541207594, min: 4.863616992509931e-06, max: 0.10049547649295525}
    preys: {mean: 0.46, sd: 0.6455499158682861, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.006179634132292927, sd: 0.002979011729569947, median: 0.00561505930503849, min: 9.727233985019861e-05, max: 0.013774187376733466}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
