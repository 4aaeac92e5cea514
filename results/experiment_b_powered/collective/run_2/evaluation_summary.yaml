# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.009750113362593217, sd: 0.03097064292098865, median: 4.9137533241153735e-05, min: 0, max: 0.20018146193854935}
preys: {mean: 0.13777777777777778, sd: 0.42593478430978965, median: 0, min: 0, max: 4}
bootstrap: {mean: 0.0010499114541390074, sd: 0.0014659918316806317, median: 0.00036366213163485585, min: 0, max: 0.007798605264698763}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 4.3961759509575866e-05, sd: 9.27709251313994e-05, median: 1.579415453218044e-05, min: 0, max: 0.00046576663172011686}
    preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
    bootstrap: {mean: 0.00021980879754787932, sd: 0.000463854625656997, median: 7.897077266090219e-05, min: 0, max: 0.0023288331586005843}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.004054957659177685, sd: 0.028285070156779654, median: 2.131159606450657e-05, min: 0, max: 0.200058678880156}
    preys: {mean: 0.02, sd: 0.1414213562373095, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0002747882958884206, sd: 0.0006086144066332024, median: 0.00010655798032253286, min: 0, max: 0.003961391989256362}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.00810781397946128, sd: 0.039569745809526276, median: 7.994432363622208e-05, min: 0, max: 0.20002050362542628}
    preys: {mean: 0.04, sd: 0.1979486637221575, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0005390698973063917, sd: 0.0005075776952492822, median: 0.00035374036178204644, min: 0, max: 0.0023426782384644066}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.006025773464145983, sd: 0.023999624438997055, median: 9.77339144191722e-06, min: 0, max: 0.10013722519819887}
    preys: {mean: 0.06, sd: 0.23989793748209526, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.00025773464145984067, sd: 0.000482170275362489, median: 9.363880985213738e-05, min: 0, max: 0.002958736625524191}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.006070801050693, sd: 0.02398187039954156, median: 3.578499026784362e-05, min: 0, max: 0.10010084498064778}
    preys: {mean: 0.06, sd: 0.23989793748209529, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0007080105069300013, sd: 0.0009433441212368508, median: 0.0003410474247263165, min: 0, max: 0.004565215397882027}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.020150445605890962, sd: 0.04519179351371763, median: 0.00014760062526248112, min: 1.4800013046406773e-05, max: 0.20018146193854935}
    preys: {mean: 0.2, sd: 0.45175395145262565, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.001504456058909668, sd: 0.0014288222180028178, median: 0.0010359649624484242, min: 0.00014800013046406774, max: 0.0062815290311763325}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.007036769546551223, sd: 0.020226380456235652, median: 1.6995654740971457e-05, min: 0, max: 0.10000478173904948}
    preys: {mean: 0.14, sd: 0.4045657788144654, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.0007353909310244841, sd: 0.0010580855420070131, median: 0.00020866324223076238, min: 0, max: 0.005126214264837806}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.01008540969768523, sd: 0.024726387639954023, median: 0.0001113550128285053, min: 2.2223392875206235e-06, max: 0.10002042472844279}
    preys: {mean: 0.2, sd: 0.4948716593053931, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.0017081939537046207, sd: 0.0013492386943398111, median: 0.0011754580103482872, min: 4.444678575041247e-05, max: 0.004688964133463801}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.026175087500223983, sd: 0.0406972043091879, median: 0.000269166862920629, min: 3.6486787460165985e-05, max: 0.20008028415437754}
    preys: {mean: 0.52, sd: 0.8141603913585719, median: 0, min: 0, max: 4}
    bootstrap: {mean: 0.0035017500044797582, sd: 0.0018750138102263617, median: 0.0031992137992271205, min: 0.00017498956585410258, max: 0.007798605264698763}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
