# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.013539608336423517, sd: 0.038414326978324705, median: 0.00015194561975610587, min: 0, max: 0.20205833547408125}
preys: {mean: 0.15555555555555556, sd: 0.39232932143962024, median: 0, min: 0, max: 2}
bootstrap: {mean: 0.0023939400994301818, sd: 0.002745135893882301, median: 0.0014626120673521454, min: 0, max: 0.015572424325905105}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.004103295574215071, sd: 0.028280664693690182, median: 2.1738238329059532e-05, min: 0, max: 0.20007422707171876}
    preys: {mean: 0.02, sd: 0.14142135623730942, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0005164778710753581, sd: 0.0009122693525392759, median: 0.00010869119164529766, min: 0, max: 0.0045366745813193434}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.008117596710081158, sd: 0.03970943349837219, median: 3.571381461187423e-05, min: 0, max: 0.20107014503972023}
    preys: {mean: 0.04, sd: 0.1979486637221575, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0005879835504057883, sd: 0.0010075595887557068, median: 0.00017856907305937117, min: 0, max: 0.0053507251986011015}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.028403869325175447, sd: 0.070198749608261, median: 0.0003526052607796596, min: 0, max: 0.20205833547408125}
    preys: {mean: 0.14, sd: 0.35050983275386555, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0020193466258772532, sd: 0.001814475917584326, median: 0.0016117832325589175, min: 0, max: 0.010291677370406163}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.006062068106576395, sd: 0.024009370635938707, median: 3.470103070338003e-05, min: 0, max: 0.10021881727838614}
    preys: {mean: 0.06, sd: 0.23989793748209529, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0006206810657639422, sd: 0.0008141947981160607, median: 0.00034701030703380027, min: 0, max: 0.003822251513102055}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.0061963263921585845, sd: 0.02401462697637075, median: 0.00013436178806871862, min: 0, max: 0.10051146699398786}
    preys: {mean: 0.06, sd: 0.23989793748209526, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0019632639215858443, sd: 0.002381808731423375, median: 0.001343617880687186, min: 0, max: 0.011135139756698885}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.02836286705319351, sd: 0.04965277442957417, median: 0.0004812025376366068, min: 4.9843005712776325e-05, max: 0.20040450688870942}
    preys: {mean: 0.28, sd: 0.4965184913423648, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.003628670531935096, sd: 0.0019338927212548117, median: 0.0035315946308815344, min: 0.0004984300571277633, max: 0.00751773032038262}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.005083319564793133, sd: 0.015177084192044844, median: 5.2276331327191566e-05, min: 0, max: 0.050214442011636606}
    preys: {mean: 0.1, sd: 0.3030457633656632, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0016663912958626375, sd: 0.0016024168482658828, median: 0.0010455266265438313, min: 0, max: 0.0055149204973339}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.010164114594893928, sd: 0.020244647667932613, median: 0.00014619024771440268, min: 9.988355217869678e-07, max: 0.05033310431802947}
    preys: {mean: 0.2, sd: 0.4040610178208843, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0032822918978785524, sd: 0.0022577566050914063, median: 0.0027702155878891995, min: 1.9976710435739358e-05, max: 0.011306218781843206}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.025363017706724354, sd: 0.03238490129185339, median: 0.0005028275958838019, min: 8.163187316790677e-05, max: 0.10049381481623229}
    preys: {mean: 0.5, sd: 0.6468132241526726, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.007260354134487171, sd: 0.002939248799204344, median: 0.007294846815254772, min: 0.0016326374633581354, max: 0.015572424325905105}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
