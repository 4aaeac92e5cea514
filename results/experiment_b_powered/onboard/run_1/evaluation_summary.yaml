# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.009509878676935483, sd: 0.02955132337582085, median: 0.0001269134786193265, min: 0, max: 0.2006333716920563}
preys: {mean: 0.1288888888888889, sd: 0.35480928860359146, median: 0, min: 0, max: 2}
bootstrap: {mean: 0.00211130544112183, sd: 0.0026408312091977704, median: 0.001148473582237844, min: 0, max: 0.015499520914081216}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.008112057569059661, sd: 0.0396675781383685, median: 0, min: 0, max: 0.2005294303646222}
    preys: {mean: 0.04, sd: 0.19794866372215747, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0005602878452983001, sd: 0.0011289645082752165, median: 0, min: 0, max: 0.00598987995271681}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.004146101553469149, sd: 0.0283550420500491, median: 8.491923847786487e-05, min: 0, max: 0.2006333716920563}
    preys: {mean: 0.02, sd: 0.14142135623730942, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0007305077673457575, sd: 0.0008759886274182521, median: 0.0004245961923893244, min: 0, max: 0.003364503395100198}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.00826798341684181, sd: 0.03959961334194311, median: 0.00021055143386988377, min: 0, max: 0.20048911597373084}
    preys: {mean: 0.04, sd: 0.1979486637221575, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0013399170842090418, sd: 0.0013069864280513394, median: 0.0009525916531693254, min: 0, max: 0.0076244186048839814}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.0020520127996429514, sd: 0.014185096653867831, median: 1.846426576776035e-05, min: 0, max: 0.10034853102463423}
    preys: {mean: 0.02, sd: 0.14142135623730942, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0005201279964295176, sd: 0.0008178392397163294, median: 0.0001846426576776035, min: 0, max: 0.0034853102463422757}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.012158101692543444, sd: 0.03285883325426438, median: 0.00012490009146106095, min: 0, max: 0.1005327367083135}
    preys: {mean: 0.12, sd: 0.328260722659316, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0015810169254344125, sd: 0.0015457666666012777, median: 0.0011506717222775934, min: 0, max: 0.0069278732551195914}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.008278312986586685, sd: 0.027456006590264707, median: 0.00024413437151404708, min: 1.373690527037433e-05, max: 0.10070945739200474}
    preys: {mean: 0.08, sd: 0.27404751561786983, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.002783129865866854, sd: 0.0022270908896991726, median: 0.002373174382947884, min: 0.0001373690527037433, max: 0.012084032209285712}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.007074755015806178, sd: 0.01754953212754263, median: 4.755428451692529e-05, min: 0, max: 0.05044096491577247}
    preys: {mean: 0.14, sd: 0.3505098327538656, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0014951003161235202, sd: 0.0018934819248090046, median: 0.000747768277447125, min: 0, max: 0.008819298315449444}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.01416362003052255, sd: 0.026822315334274566, median: 0.00016605278408765475, min: 2.1360393832320646e-05, max: 0.10032505566034663}
    preys: {mean: 0.28, sd: 0.536047515408392, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.0032724006104509766, sd: 0.002807681113556012, median: 0.0024437537285174893, min: 0.00042720787664641294, max: 0.015499520914081216}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.021335963027946905, sd: 0.026926367161543577, median: 0.0004365417922070842, min: 9.856353106479053e-05, max: 0.10039591223552}
    preys: {mean: 0.42, sd: 0.5379477252503635, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.006719260558938086, sd: 0.002983234334669008, median: 0.006434930778259007, min: 0.0019712706212958106, max: 0.014827110022264353}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
