# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.010741783650109315, sd: 0.03332601867704912, median: 0.0001546542284552306, min: 0, max: 0.20079513761052023}
preys: {mean: 0.13777777777777778, sd: 0.4259347843097897, median: 0, min: 0, max: 4}
bootstrap: {mean: 0.002176621063298214, sd: 0.0023427045095517755, median: 0.0013171035009011882, min: 0, max: 0.013208587024896702}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 7.848194654220143e-05, sd: 0.00012801753971026006, median: 2.3739414200331576e-05, min: 0, max: 0.0005728158857129281}
    preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
    bootstrap: {mean: 0.0003924097327110072, sd: 0.0006400876985513005, median: 0.00011869707100165787, min: 0, max: 0.0028640794285646407}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.008162087132789951, sd: 0.0395915611317797, median: 0.00014472239325005157, min: 0, max: 0.20021006157036259}
    preys: {mean: 0.04, sd: 0.19794866372215747, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0008104356639497492, sd: 0.0007426705047918642, median: 0.0006827188237954621, min: 0, max: 0.0036499089172286206}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.01231483549935155, sd: 0.04805220295198598, median: 0.00025420003544220885, min: 0, max: 0.20079513761052023}
    preys: {mean: 0.06, sd: 0.23989793748209529, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0015741774967577343, sd: 0.001129542795622631, median: 0.001271000177211044, min: 0, max: 0.004696132697422716}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.0040686248837958575, sd: 0.019805189550314645, median: 3.824545568388513e-05, min: 0, max: 0.10014416302264388}
    preys: {mean: 0.04, sd: 0.1979486637221575, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0006862488379585686, sd: 0.0010252644457178022, median: 0.0003824545568388513, min: 0, max: 0.006467854546528733}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.018194851971991118, sd: 0.03882969601388239, median: 0.00019046025369037195, min: 0, max: 0.1004529818627921}
    preys: {mean: 0.18, sd: 0.3880879344916036, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0019485197199111946, sd: 0.0015425577673112768, median: 0.0015089692271582512, min: 0, max: 0.0062852038644536385}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.014296563021186717, sd: 0.03508873745745939, median: 0.00031956509711802885, min: 1.520666164017347e-05, max: 0.10075733637005493}
    preys: {mean: 0.14, sd: 0.3505098327538654, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.002965630211867177, sd: 0.0017373972720334371, median: 0.0025791590857197097, min: 0.00015206661640173468, max: 0.007573363700549363}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.005078983933446719, sd: 0.015177843759912756, median: 4.456284653605715e-05, min: 0, max: 0.050325273039597926}
    preys: {mean: 0.1, sd: 0.303045763365663, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0015796786689343534, sd: 0.0016952438948086926, median: 0.0008912569307211429, min: 0, max: 0.006505460791958514}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.005158190147973719, sd: 0.015186989324741634, median: 0.00012969364145011265, min: 2.5010082276057833e-05, max: 0.05030284349670995}
    preys: {mean: 0.1, sd: 0.303045763365663, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.003163802959474439, sd: 0.001975972257792795, median: 0.002593872829002253, min: 0.0005002016455211566, max: 0.009768128222742508}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.029323434313905983, sd: 0.045287711360564586, median: 0.0004312851228444546, min: 0.00014398476657987127, max: 0.2003951151158428}
    preys: {mean: 0.58, sd: 0.9055385138137414, median: 0, min: 0, max: 4}
    bootstrap: {mean: 0.006468686278119685, sd: 0.002488334372653805, median: 0.006333501507386227, min: 0.0023105174025022366, max: 0.013208587024896702}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
