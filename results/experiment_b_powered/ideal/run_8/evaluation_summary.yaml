# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.05008985577813494, sd: 0.0795473595124475, median: 0.006164191025973872, min: 0.0002951483148931912, max: 0.6059638009691177}
preys: {mean: 0.44222222222222224, sd: 0.6171234689242154, median: 0, min: 0, max: 3}
bootstrap: {mean: 0.044160807196247584, sd: 0.025121428435632375, median: 0.03693440662226958, min: 0.001475741574465956, max: 0.12068887531231232}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.07155388877917736, sd: 0.11224045220300218, median: 0.00435847670005895, min: 0.0002951483148931912, max: 0.4072228194934257}
    preys: {mean: 0.34, sd: 0.5573259772323189, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.017769443895886895, sd: 0.009990718332522673, median: 0.016623679629282517, min: 0.001475741574465956, max: 0.03611409746712878}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.06925381080238427, sd: 0.11743382820603956, median: 0.005970521297818552, min: 0.0027361986955006207, max: 0.40581984431275975}
    preys: {mean: 0.32, sd: 0.5869325309764037, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.026269054011921297, sd: 0.006193036963592872, median: 0.0275720661144708, min: 0.013680993477503104, max: 0.0367212743759077}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.0664348667222086, sd: 0.12262625350282579, median: 0.007119406026182787, min: 0.0037540291231889997, max: 0.6059638009691177}
    preys: {mean: 0.3, sd: 0.6144518047887589, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.032174333611042896, sd: 0.004622843134776665, median: 0.03255980824330665, min: 0.018770145615945, max: 0.03844601375540941}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.034531862330014984, sd: 0.046932240549078505, median: 0.0038393043681540324, min: 0.0006506850737850887, max: 0.10451841003372471}
    preys: {mean: 0.32, sd: 0.47121207149916106, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.025318623300149775, sd: 0.012611663278792568, median: 0.02103528297833222, min: 0.006506850737850887, max: 0.05696666773756179}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.05862361451084491, sd: 0.06462625999304739, median: 0.005875043901101815, min: 0.002200453909170386, max: 0.2051233215111689}
    preys: {mean: 0.54, sd: 0.6455499158682861, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.04623614510844914, sd: 0.01141462378371137, median: 0.049619433920328, min: 0.02200453909170386, max: 0.06295449178639052}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.05985335123329076, sd: 0.0644619541870899, median: 0.006816617358180101, min: 0.004015186854582724, max: 0.2064033515276844}
    preys: {mean: 0.54, sd: 0.6455499158682861, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.05853351233290764, sd: 0.0073219149801469485, median: 0.06033585316824686, min: 0.04015186854582724, max: 0.0714736857827136}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.02588683588961229, sd: 0.02729646997165501, median: 0.0030789059087481816, min: 0.000502700814438428, max: 0.10159321330382491}
    preys: {mean: 0.48, sd: 0.5436085025840129, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.037736717792245765, sd: 0.0167754775749365, median: 0.038549935242620806, min: 0.01005401628876856, max: 0.07948927347418044}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.026158063538906227, sd: 0.0289853297568615, median: 0.004602028077791072, min: 0.0010148413053624988, max: 0.10351861072091248}
    preys: {mean: 0.46, sd: 0.5788799882672805, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.06316127077812445, sd: 0.019864650439937313, median: 0.06431475927612823, min: 0.020296826107249977, max: 0.1029280940389064}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.03851240819677502, sd: 0.03978155333331714, median: 0.02962195492398416, min: 0.0027146587187938448, max: 0.15572125906511594}
    preys: {mean: 0.68, sd: 0.7938539422542743, median: 0.5, min: 0, max: 3}
    bootstrap: {mean: 0.09024816393550025, sd: 0.01627791736957432, median: 0.08822989713641882, min: 0.05429317437587689, max: 0.12068887531231232}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
