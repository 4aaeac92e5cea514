# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.01768662851287663, sd: 0.0448552052403707, median: 0.00033391652299992144, min: 0, max: 0.401026584063518}
preys: {mean: 0.23777777777777778, sd: 0.520317227585675, median: 0, min: 0, max: 3}
bootstrap: {mean: 0.0038555574497011135, sd: 0.003920244186571043, median: 0.002766115097768529, min: 0, max: 0.026153919740888574}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.004182164352058441, sd: 0.028363182337141548, median: 0, min: 0, max: 0.2007194541631952}
    preys: {mean: 0.02, sd: 0.1414213562373094, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0009108217602922068, sd: 0.001449767355059396, median: 0, min: 0, max: 0.004990337126331136}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.008338854877305322, sd: 0.03969673162117198, median: 0.0002585990778643929, min: 0, max: 0.20093710957475824}
    preys: {mean: 0.04, sd: 0.19794866372215744, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.001694274386526603, sd: 0.0017328480443787337, median: 0.0012929953893219648, min: 0, max: 0.006607691790236337}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.020711571168360036, sd: 0.08336587379467347, median: 0.0006769510380332329, min: 0, max: 0.401026584063518}
    preys: {mean: 0.1, sd: 0.41649656391752143, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.0035578558418001894, sd: 0.0024178407821084614, median: 0.003384755190166164, min: 0, max: 0.009802999736246598}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.006114279076347393, sd: 0.024050159601535878, median: 5.473030275070107e-05, min: 0, max: 0.10061150798591187}
    preys: {mean: 0.06, sd: 0.2398979374820953, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0011427907634739113, sd: 0.0013720481074608365, median: 0.0005473030275070107, min: 0, max: 0.006115079859118743}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.014325468114558332, sd: 0.040522230977386636, median: 0.00029424493003692555, min: 1.4542528101015072e-05, max: 0.20099934701648192}
    preys: {mean: 0.14, sd: 0.40456577881446554, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.003254681145583317, sd: 0.0024749003265889234, median: 0.0026297445893235143, min: 0.00014542528101015072, max: 0.009993470164819197}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.0306006787395569, sd: 0.05051434134687721, median: 0.0007721660693012436, min: 0.00010657300724022166, max: 0.20064366341475445}
    preys: {mean: 0.3, sd: 0.5050762722761053, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.006006787395569004, sd: 0.0034675677825244107, median: 0.005388445152038158, min: 0.0008216721871363057, max: 0.015925803488427318}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.00810431183691899, sd: 0.01851997907180387, median: 9.595421591560335e-05, min: 0, max: 0.0503601764855456}
    preys: {mean: 0.16, sd: 0.3703280399090204, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.0020862367383798343, sd: 0.0019341722925421603, median: 0.0013873052043640783, min: 0, max: 0.007318091155960606}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.022287099740548464, sd: 0.03062864139559426, median: 0.00041364145506417847, min: 1.0686602151857037e-05, max: 0.10072671289604904}
    preys: {mean: 0.44, sd: 0.6114552731152199, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.005741994810969301, sd: 0.003570178078077693, median: 0.0052526792942811555, min: 0.00021373204303714072, max: 0.015046075496908106}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.04451522871023576, sd: 0.04000320054122335, median: 0.05038993064742721, min: 0.0002821797733533466, max: 0.15130769598704444}
    preys: {mean: 0.88, sd: 0.7989789402348318, median: 1, min: 0, max: 3}
    bootstrap: {mean: 0.01030457420471563, sd: 0.004217226458588035, median: 0.009470021930813175, min: 0.0023237510940608114, max: 0.026153919740888574}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
