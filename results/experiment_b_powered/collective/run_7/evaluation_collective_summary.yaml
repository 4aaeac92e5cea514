# post-evaluation of runs/campaigns/experiment_b_powered/collective/run_7/best.txt
config: "configs/predator_prey/collective.yaml"
trial_steps: 5000
samples: 900
failed: 0
fitness: {mean: 0.20860500034664187, sd: 0.16730627982027935, median: 0.2046887397126516, min: 0, max: 1.005404986906998}
preys: {mean: 2.4277777777777776, sd: 2.337560395930435, median: 2, min: 0, max: 13}
bootstrap: {mean: 0.069935369194444, sd: 0.04561151413716513, median: 0.05930868450239572, min: 0, max: 0.22169812682368817}
robots: {mean: 11.666666666666666, sd: 6.239563031960752, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3016664144560424, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 100
    fitness: {mean: 0.0779244719984734, sd: 0.11963734913060595, median: 0.005306453105951567, min: 0, max: 0.6057303489939667}
    preys: {mean: 0.37, sd: 0.5972157622389641, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.01962235999236695, sd: 0.011863717576505372, median: 0.019858683963512064, min: 0, max: 0.056076096369696724}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 100
    fitness: {mean: 0.20897575185549222, sd: 0.19138972452579583, median: 0.20613729520219487, min: 0.0015029825463398114, max: 0.8051178686247032}
    preys: {mean: 1.01, sd: 0.9586922911398157, median: 1, min: 0, max: 4}
    bootstrap: {mean: 0.03487875927746067, sd: 0.011799444295983966, median: 0.034644125802507184, min: 0.007514912731699057, max: 0.07475201314636656}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 100
    fitness: {mean: 0.2940771970582391, sd: 0.217745565689562, median: 0.2124695693391046, min: 0.005116686476925364, max: 1.005404986906998}
    preys: {mean: 1.42, sd: 1.0934146311237818, median: 1, min: 0, max: 5}
    bootstrap: {mean: 0.05038598529119518, sd: 0.013662237522567698, median: 0.05093625547660619, min: 0.018687116525670525, max: 0.07842322487427839}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 100
    fitness: {mean: 0.10358203064889629, sd: 0.09192037321036428, median: 0.10268646435234352, min: 0.0004730325643385755, max: 0.4040556425859254}
    preys: {mean: 1, sd: 0.9211323729436766, median: 1, min: 0, max: 4}
    bootstrap: {mean: 0.03582030648896326, sd: 0.017420915985365736, median: 0.03395446626216887, min: 0.004730325643385755, max: 0.08256698874579071}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 100
    fitness: {mean: 0.20471434949673178, sd: 0.14168534218887044, median: 0.2051769890582834, min: 0.0017949111311875861, max: 0.604722872715766}
    preys: {mean: 1.98, sd: 1.4211959681190982, median: 2, min: 0, max: 6}
    bootstrap: {mean: 0.06714349496731781, sd: 0.020024112350411793, median: 0.06690824873761993, min: 0.013559872915804716, max: 0.12550541167186982}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 100
    fitness: {mean: 0.32718566245061703, sd: 0.15110093124925725, median: 0.3102415775734906, min: 0.008710374445196536, max: 0.7080907717595347}
    preys: {mean: 3.18, sd: 1.5134414592263066, median: 3, min: 0, max: 7}
    bootstrap: {mean: 0.09185662450617045, sd: 0.015339217536316374, median: 0.09264279479314261, min: 0.051636201338576604, max: 0.13026965805639157}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 100
    fitness: {mean: 0.10858625497856317, sd: 0.059088770858739224, median: 0.10284164713977967, min: 0.00033421605832287433, max: 0.3014423395632403}
    preys: {mean: 2.11, sd: 1.1882845627290641, median: 2, min: 0, max: 6}
    bootstrap: {mean: 0.061725099571263105, sd: 0.02698931262972473, median: 0.05707247199235821, min: 0.006684321166457487, max: 0.1295533834506983}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 100
    fitness: {mean: 0.21553049685185224, sd: 0.09997563286962441, median: 0.2051801099086109, min: 0.0043899540367098484, max: 0.4566367943677713}
    preys: {mean: 4.2, sd: 2.00504414420282, median: 4, min: 0, max: 9}
    bootstrap: {mean: 0.11060993703704616, sd: 0.027489425475130298, median: 0.10979072872506346, min: 0.03257436841129287, max: 0.1764759362360576}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 100
    fitness: {mean: 0.3368687877809106, sd: 0.11927163537305709, median: 0.30851706423105774, min: 0.10705329453483985, max: 0.6572829883748558}
    preys: {mean: 6.58, sd: 2.3875941993157173, median: 6, min: 2, max: 13}
    bootstrap: {mean: 0.15737575561821246, sd: 0.026188087882834374, median: 0.1565939139355682, min: 0.07865499086996726, max: 0.22169812682368817}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
