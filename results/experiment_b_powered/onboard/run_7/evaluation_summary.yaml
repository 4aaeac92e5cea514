# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.0131396876078506, sd: 0.04534874652167726, median: 0.00015824213033688707, min: 0, max: 0.40112605004407004}
preys: {mean: 0.15777777777777777, sd: 0.4472080620136657, median: 0, min: 0, max: 3}
bootstrap: {mean: 0.0028142940369737944, sd: 0.003264086293434969, median: 0.0015678873449767403, min: 0, max: 0.01710112272542837}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.00014363353824095682, sd: 0.00025421632229432397, median: 1.6175761652594625e-06, min: 0, max: 0.0009801337589671994}
    preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
    bootstrap: {mean: 0.0007181676912047844, sd: 0.00127108161147162, median: 8.087880826297313e-06, min: 0, max: 0.004900668794835997}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.000250133961016689, sd: 0.000318248979932921, median: 0.00011995605093578901, min: 0, max: 0.0012539199205744693}
    preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
    bootstrap: {mean: 0.001250669805083446, sd: 0.0015912448996646049, median: 0.000599780254678945, min: 0, max: 0.0062695996028723465}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.03646596756756844, sd: 0.10461477751705418, median: 0.0003344369809439113, min: 0, max: 0.40112605004407004}
    preys: {mean: 0.18, sd: 0.522552604519197, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.002329837837842162, sd: 0.0022652393097285757, median: 0.0016721849047195564, min: 0, max: 0.00812462254673787}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.0020947147611717894, sd: 0.014223952688408625, median: 2.4634454425865923e-05, min: 0, max: 0.10065806450802836}
    preys: {mean: 0.02, sd: 0.14142135623730948, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0009471476117178943, sd: 0.0014643551558052126, median: 0.0002463445442586592, min: 0, max: 0.0065806450802835675}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.0061605950095869715, sd: 0.023991285198160427, median: 8.894630001269463e-05, min: 0, max: 0.10017893381908041}
    preys: {mean: 0.06, sd: 0.23989793748209526, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.001605950095869694, sd: 0.0014778438847207055, median: 0.0008894630001269463, min: 0, max: 0.005300136204688154}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.02843659993703659, sd: 0.05729448881569651, median: 0.00054191505617999, min: 7.628033242241443e-06, max: 0.3005084508981992}
    preys: {mean: 0.28, sd: 0.5728553615932406, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.004365999370365947, sd: 0.0030754908864984447, median: 0.003888587000855305, min: 7.628033242241443e-05, max: 0.012213421816824683}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.00608195226175498, sd: 0.019292264515476682, median: 4.4800101856641466e-05, min: 0, max: 0.10027832656124595}
    preys: {mean: 0.12, sd: 0.3854496446637728, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.0016390452350995663, sd: 0.001989509345848705, median: 0.0008331861043957042, min: 0, max: 0.008420786655237853}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.015256662010669159, sd: 0.029123420852131807, median: 0.0002686108545714742, min: 1.1790147368665045e-06, max: 0.1508010904952422}
    preys: {mean: 0.3, sd: 0.5802884574739972, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.005133240213383113, sd: 0.0037363611486944453, median: 0.0048963492319716966, min: 2.358029473733009e-05, max: 0.016021809904844354}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.02336692942360988, sd: 0.03386459438450231, median: 0.0005088818676995162, min: 7.15471955514404e-05, max: 0.10064029765567484}
    preys: {mean: 0.46, sd: 0.6764251772429553, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.007338588472197545, sd: 0.0037600113354603485, median: 0.006442942490571292, min: 0.001430943911028808, max: 0.01710112272542837}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
