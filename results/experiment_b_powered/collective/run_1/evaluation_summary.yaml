# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.0118254039802038, sd: 0.035869490553278094, median: 3.5170055549291746e-05, min: 0, max: 0.2001530588528344}
preys: {mean: 0.1511111111111111, sd: 0.43182021243494223, median: 0, min: 0, max: 3}
bootstrap: {mean: 0.0005578050693163519, sd: 0.0006697653667681974, median: 0.0003218575490433944, min: 0, max: 0.00376440220162707}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.004011533073547708, sd: 0.0282826138360195, median: 3.588685893036351e-06, min: 0, max: 0.2}
    preys: {mean: 0.02, sd: 0.14142135623730934, median: 0, min: 0, max: 1}
    bootstrap: {mean: 5.76653677385396e-05, sd: 9.911313801073726e-05, median: 8.899460087600804e-06, min: 0, max: 0.0006150490456186783}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.004038151210565917, sd: 0.028281892956003283, median: 3.0509693445958657e-05, min: 0, max: 0.2000214771017183}
    preys: {mean: 0.02, sd: 0.14142135623730942, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.00019075605282958642, sd: 0.00019901941450213627, median: 0.00014476840849165175, min: 0, max: 0.0008421548288950527}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.016086778184547647, sd: 0.054797814330010707, median: 8.157459839282802e-05, min: 0, max: 0.20008275505738293}
    preys: {mean: 0.08, sd: 0.2740475156178698, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.00043389092273824495, sd: 0.0004450849366088599, median: 0.0003680507560390262, min: 0, max: 0.0026256574965100882}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.006011698909492403, sd: 0.02398825640345131, median: 9.700216951961037e-06, min: 0, max: 0.10001162094561944}
    preys: {mean: 0.06, sd: 0.2398979374820953, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.00011698909492404738, sd: 0.00012867592368066914, median: 9.351027460139503e-05, min: 0, max: 0.0005559523079653434}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.010051119217479176, sd: 0.030316791412584632, median: 3.337857980246378e-05, min: 7.240408591320597e-07, max: 0.10019226461116215}
    preys: {mean: 0.1, sd: 0.303045763365663, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0005111921747917512, sd: 0.0005749844553257601, median: 0.00032647552572336177, min: 7.2404085913205966e-06, max: 0.00257443210353355}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.024087735251320276, sd: 0.051746170201730717, median: 8.623816386505264e-05, min: 1.922715935587898e-05, max: 0.2001530588528344}
    preys: {mean: 0.24, sd: 0.5174505793221383, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.0008773525132029155, sd: 0.0005365367289586368, median: 0.0006990307843693451, min: 0.0001922715935587898, max: 0.002331015089725458}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.001017008041421256, sd: 0.007068895059493613, median: 1.0078452387504518e-05, min: 0, max: 0.050001820600687884}
    preys: {mean: 0.02, sd: 0.14142135623730945, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.00034016082842512645, sd: 0.0003299328053305836, median: 0.00019619711627953679, min: 0, max: 0.0014945064501721895}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.020044540093529965, sd: 0.031936451546672705, median: 5.136110073288731e-05, min: 3.479133200769009e-06, max: 0.10003507275589782}
    preys: {mean: 0.4, sd: 0.6388765649999399, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.0008908018705992596, sd: 0.0008182094566583293, median: 0.0006472922304189936, min: 6.958266401538018e-05, max: 0.00376440220162707}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.02108007183992988, sd: 0.036545498981155264, median: 9.966290733254174e-05, min: 3.2884036159034655e-05, max: 0.15008576246050026}
    preys: {mean: 0.42, sd: 0.7309485031694877, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.0016014367985976946, sd: 0.0006809214933959845, median: 0.0014668169898252154, min: 0.0006576807231806931, max: 0.0034870656345075738}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
