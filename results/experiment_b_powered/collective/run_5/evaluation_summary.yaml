# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.0172276765685765, sd: 0.0500053245397707, median: 0.0007093681349179846, min: 0, max: 0.4022906903751979}
preys: {mean: 0.18222222222222223, sd: 0.4453615877304493, median: 0, min: 0, max: 2}
bootstrap: {mean: 0.006974488890832189, sd: 0.005676189770867606, median: 0.0058806800239887885, min: 0, max: 0.027750580135770413}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.000458003008909649, sd: 0.00047645853102519205, median: 0.0004047688068612536, min: 0, max: 0.0014575526032389566}
    preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
    bootstrap: {mean: 0.0022900150445482447, sd: 0.0023822926551259603, median: 0.002023844034306268, min: 0, max: 0.007287763016194783}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.016859028640285278, sd: 0.06806838105890062, median: 0.0009029768954823661, min: 0, max: 0.40087326113898386}
    preys: {mean: 0.08, sd: 0.3404678653660854, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.004295143201426378, sd: 0.0026036687310393917, median: 0.004092202172488794, min: 0, max: 0.010841186025348464}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.04529083873864691, sd: 0.10137135990796833, median: 0.0014582387114696067, min: 0.00021313762823191377, max: 0.4022906903751979}
    preys: {mean: 0.22, sd: 0.5066899385990916, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.006454193693234491, sd: 0.002770763864980698, median: 0.006498614904374741, min: 0.0010656881411595688, max: 0.013005674798862013}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.016239933755741644, sd: 0.042184692343657654, median: 0.00029035455273801925, min: 0, max: 0.20023245079579005}
    preys: {mean: 0.16, sd: 0.42185208743524005, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.0023993375574164295, sd: 0.0023369824898079863, median: 0.0021155361472026185, min: 0, max: 0.008162944272736079}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.0065810166513433025, sd: 0.023987110888053668, median: 0.00062528833073371, min: 0, max: 0.10073834168667821}
    preys: {mean: 0.06, sd: 0.23989793748209529, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.005810166513433026, sd: 0.0032829775581757004, median: 0.006153597566607261, min: 0, max: 0.013171757959765504}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.02308838224378023, sd: 0.04646832984376487, median: 0.0011445812977775387, min: 0.00020098025125338945, max: 0.20088217886379342}
    preys: {mean: 0.22, sd: 0.4646701704940172, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.01088382243780226, sd: 0.0034656902132808734, median: 0.010228727421767031, min: 0.0020098025125338944, max: 0.0177128012907557}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.009207708400034077, sd: 0.024115581994356112, median: 0.00023775266564238993, min: 0, max: 0.10033564740370512}
    preys: {mean: 0.18, sd: 0.48191793695522867, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.004154168000681567, sd: 0.002746579195826123, median: 0.004000248151039771, min: 0, max: 0.01421616098180286}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.009444306256781339, sd: 0.021907137347977473, median: 0.0004394410353834988, min: 2.588200933494179e-06, max: 0.1002424361022309}
    preys: {mean: 0.18, sd: 0.43752550946038743, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.008886125135626742, sd: 0.004285113426243834, median: 0.008508896963676285, min: 5.176401866988358e-05, max: 0.020931837256137797}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.027879871421666026, sd: 0.030691726706411127, median: 0.001218039581850251, min: 0.00042642916278336055, max: 0.1013294786380986}
    preys: {mean: 0.54, sd: 0.6131218209678554, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.0175974284333205, sd: 0.005061441475564684, median: 0.018281192700951465, min: 0.007262587458040342, max: 0.027750580135770413}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
