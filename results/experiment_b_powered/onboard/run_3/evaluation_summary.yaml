# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.010092366652811446, sd: 0.03286143551640311, median: 6.24977784123018e-05, min: 0, max: 0.20017132262982215}
preys: {mean: 0.12444444444444444, sd: 0.36868245253097776, median: 0, min: 0, max: 3}
bootstrap: {mean: 0.0009833794469022495, sd: 0.0011901476880354508, median: 0.0005181790283857757, min: 0, max: 0.0073473910946531655}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.01204102565827591, sd: 0.047970878626806976, median: 1.5217906568742023e-05, min: 0, max: 0.20001946753211725}
    preys: {mean: 0.06, sd: 0.23989793748209529, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.00020512829137954498, sd: 0.0005042635814020309, median: 4.4380646735736476e-05, min: 0, max: 0.0030283955325846575}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.012103329436953652, sd: 0.04797518843107695, median: 3.964404272278176e-05, min: 0, max: 0.20017132262982215}
    preys: {mean: 0.06, sd: 0.2398979374820953, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.000516647184768258, sd: 0.0006979021985699822, median: 0.0001900582145279999, min: 0, max: 0.00301248018335322}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.0041743832342036515, sd: 0.02826914257057652, median: 0.000122829049573802, min: 2.2473023077042587e-07, max: 0.20006581153050554}
    preys: {mean: 0.02, sd: 0.1414213562373094, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0008719161710182516, sd: 0.0008763746003716931, median: 0.0005433526250865771, min: 1.1236511538521294e-06, max: 0.003234899829383743}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.004033071000406923, sd: 0.019798817206845808, median: 9.480708666164998e-06, min: 0, max: 0.10009531485905894}
    preys: {mean: 0.04, sd: 0.1979486637221575, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.00033071000406922836, sd: 0.0006430433613940665, median: 9.060707433118114e-05, min: 0, max: 0.003050738139389846}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.010083950492099434, sd: 0.030287482265192806, median: 5.446292730797286e-05, min: 0, max: 0.10004970508745661}
    preys: {mean: 0.1, sd: 0.3030457633656631, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0008395049209943596, sd: 0.0009691493384743238, median: 0.00042860807182041363, min: 0, max: 0.0035631575685682137}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.012182429261737826, sd: 0.03281868460259636, median: 0.00013811228301006143, min: 1.3636725125689255e-05, max: 0.10051941740278206}
    preys: {mean: 0.12, sd: 0.3282607226593161, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.001824292617378246, sd: 0.0016883508116383652, median: 0.0012854839054764456, min: 4.5530178535892395e-05, max: 0.0073473910946531655}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.003026947044756982, sd: 0.011991781379854778, median: 1.546178359041996e-05, min: 0, max: 0.050025159570973955}
    preys: {mean: 0.06, sd: 0.23989793748209526, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.000538940895139639, sd: 0.0006884480912540957, median: 0.0002791955571956193, min: 0, max: 0.0035035681468538584}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.005070612731820955, sd: 0.015143502061717584, median: 7.098182542234312e-05, min: 0, max: 0.050081507008388274}
    preys: {mean: 0.1, sd: 0.30304576336566297, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.001412254636419164, sd: 0.001032656343115775, median: 0.0011259176199254577, min: 0, max: 0.004258561641369024}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.028115551015047688, sd: 0.03521203354618122, median: 0.00023867930024889562, min: 3.396894210700999e-05, max: 0.15004715332106938}
    preys: {mean: 0.56, sd: 0.7045044574821686, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.002311020300953555, sd: 0.0012280520265352595, median: 0.0019680496151153965, min: 0.0006279707153419186, max: 0.005708920706007253}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
