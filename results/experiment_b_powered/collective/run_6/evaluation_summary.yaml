# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.03263572172519955, sd: 0.06228885488921885, median: 0.0007948341573874922, min: 0, max: 0.401872015542937}
preys: {mean: 0.39555555555555555, sd: 0.7181873853770492, median: 0, min: 0, max: 4}
bootstrap: {mean: 0.007172623738388362, sd: 0.0070751011937124205, median: 0.005215730639383003, min: 0, max: 0.03337881963230345}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.008340088018540108, sd: 0.0396395966735044, median: 0.00013280639433639697, min: 0, max: 0.20069551935379887}
    preys: {mean: 0.04, sd: 0.1979486637221575, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.001700440092700533, sd: 0.002140168079236807, median: 0.0006640319716819848, min: 0, max: 0.009794905393551039}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.03268523374052667, sd: 0.07405440660917831, median: 0.0008138603400419675, min: 0, max: 0.20121182278020325}
    preys: {mean: 0.16, sd: 0.37032803990902047, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0034261687026332925, sd: 0.003276454780414938, median: 0.0032295579333968915, min: 0, max: 0.01235763278606328}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.04910715095005184, sd: 0.10361280042710681, median: 0.0012392459976799013, min: 2.8391130543784566e-05, max: 0.401872015542937}
    preys: {mean: 0.24, sd: 0.5174505793221381, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.005535754750259189, sd: 0.003550118749020915, median: 0.005460599227469587, min: 0.00014195565271892283, max: 0.013175127439210815}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.010196336215551372, sd: 0.03030956062465577, median: 0.00010721113651717594, min: 0, max: 0.1003642631669636}
    preys: {mean: 0.1, sd: 0.30304576336566313, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0019633621555137284, sd: 0.002500293737363221, median: 0.0009371624445307821, min: 0, max: 0.010141107770607566}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.02062639595414187, sd: 0.049634613897347885, median: 0.0006568837687353465, min: 0, max: 0.2009009635912177}
    preys: {mean: 0.2, sd: 0.4948716593053934, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.006263959541418631, sd: 0.0047676353564952405, median: 0.005631276703907317, min: 0, max: 0.021091818039466026}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.05896618845567127, sd: 0.07318262534305253, median: 0.0016938263854803862, min: 5.7326758974156126e-05, max: 0.30128827541872416}
    preys: {mean: 0.58, sd: 0.7309485031694877, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.009661884556712564, sd: 0.004131737766279749, median: 0.008962440487544805, min: 0.0005732675897415613, max: 0.019795672075215476}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.01828231440113985, sd: 0.03155882427070181, median: 0.0004258499164948653, min: 0, max: 0.15025004824118196}
    preys: {mean: 0.36, sd: 0.6311634866964149, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.005646288022796969, sd: 0.004723635667958429, median: 0.004274633338720298, min: 0, max: 0.016637747494739813}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.031530037671540126, sd: 0.03770431292094802, median: 0.000948508691624751, min: 8.660746281098366e-05, max: 0.15095154189744536}
    preys: {mean: 0.62, sd: 0.7529533687488248, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.010600753430802532, sd: 0.006116668598989008, median: 0.009650462037476585, min: 0.0017321492562196732, max: 0.028570805749362018}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.06398775011963291, sd: 0.0560713831458114, median: 0.051320224153084, min: 0.0003022089811781272, max: 0.20121624858302858}
    preys: {mean: 1.26, sd: 1.1214058232451638, median: 1, min: 0, max: 4}
    bootstrap: {mean: 0.01975500239265785, sd: 0.008161100761972509, median: 0.019118935560112904, min: 0.004925156462682475, max: 0.03337881963230345}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
