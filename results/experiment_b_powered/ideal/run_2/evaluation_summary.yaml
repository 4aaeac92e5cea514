# post-evaluation of best.txt
samples: 450
failed: 0
fitness: {mean: 0.042820173374397315, sd: 0.06811617964021553, median: 0.005760140724533451, min: 0, max: 0.4076474574662125}
preys: {mean: 0.4711111111111111, sd: 0.7552701908082202, median: 0, min: 0, max: 4}
bootstrap: {mean: 0.04543617022182585, sd: 0.0332454994467532, median: 0.03427689363582952, min: 0, max: 0.131077928492583}
robots: {mean: 11.666666666666666, sd: 6.243036209536663, median: 10, min: 5, max: 20}
preys_present: {mean: 5.666666666666667, sd: 3.3035042472810514, median: 5, min: 2, max: 10}
conditions:
  "5 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.018648503537158287, sd: 0.05545773615600832, median: 0.0022896910172027414, min: 0, max: 0.20630372090884297}
    preys: {mean: 0.08, sd: 0.2740475156178697, median: 0, min: 0, max: 1}
    bootstrap: {mean: 0.013242517685791454, sd: 0.01007230428946837, median: 0.011020743785498846, min: 0, max: 0.0315186045442149}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "5 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.03254263441649381, sd: 0.08073300414996237, median: 0.0054325011964514325, min: 0.00020997461677007813, max: 0.405293703187742}
    preys: {mean: 0.14, sd: 0.4045657788144656, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.022713172082469025, sd: 0.009683133237787332, median: 0.022999551111800673, min: 0.0010498730838503906, max: 0.03697177187471325}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "5 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.058072480813881125, sd: 0.09760393662645941, median: 0.006720367074564161, min: 0.0022523190011537555, max: 0.4076474574662125}
    preys: {mean: 0.26, sd: 0.4869731585445516, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.030362404069405637, sd: 0.005831737308692178, median: 0.03156749558057029, min: 0.011261595005768777, max: 0.038237287331062714}
    robots: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "10 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.028130348517384846, sd: 0.049189238627824546, median: 0.0025401913416707557, min: 0, max: 0.20583096016545882}
    preys: {mean: 0.26, sd: 0.48697315854455164, median: 0, min: 0, max: 2}
    bootstrap: {mean: 0.0213034851738485, sd: 0.014622791910556578, median: 0.018075434255069876, min: 0, max: 0.058309601654588115}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "10 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.036111454314151976, sd: 0.0654595020061471, median: 0.004412972626947179, min: 0.0005291075215701701, max: 0.305465878231415}
    preys: {mean: 0.32, sd: 0.6527805519311919, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.04111454314151975, sd: 0.015192536506450477, median: 0.041115339442557554, min: 0.0052910752157017005, max: 0.06421135320174642}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "10 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.07773333655667111, sd: 0.08824312020676713, median: 0.007143428652681572, min: 0.001270583049312843, max: 0.3062395013238418}
    preys: {mean: 0.72, sd: 0.8815570640309435, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.05733336556671112, sd: 0.01073201130590643, median: 0.05887193663481188, min: 0.01270583049312843, max: 0.07295136770986393}
    robots: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
  "20 robots, 2 preys":
    samples: 50
    fitness: {mean: 0.021940452697822185, sd: 0.03228275540299375, median: 0.0024050867318922845, min: 0, max: 0.15352354158417753}
    preys: {mean: 0.4, sd: 0.6388765649999399, median: 0, min: 0, max: 3}
    bootstrap: {mean: 0.03880905395644374, sd: 0.026937124760661225, median: 0.0317597770873268, min: 0, max: 0.12537898695197405}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 2, sd: 0, median: 2, min: 2, max: 2}
  "20 robots, 5 preys":
    samples: 50
    fitness: {mean: 0.04481938150113839, sd: 0.04421810259543458, median: 0.053043953436913885, min: 0.0006576131689631153, max: 0.1555025036698197}
    preys: {mean: 0.82, sd: 0.8734169352933016, median: 1, min: 0, max: 3}
    bootstrap: {mean: 0.07638763002276754, sd: 0.02639041009996649, median: 0.0773122600773125, min: 0.013152263379262306, max: 0.12628888647591946}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 5, sd: 0, median: 5, min: 5, max: 5}
  "20 robots, 10 preys":
    samples: 50
    fitness: {mean: 0.06738296801487377, sd: 0.048900730584150766, median: 0.05590968158061797, min: 0.0024926952941964485, max: 0.2048895472274368}
    preys: {mean: 1.24, sd: 0.9806287029560292, median: 1, min: 0, max: 4}
    bootstrap: {mean: 0.10765936029747564, sd: 0.019223634239874242, median: 0.11197377836766037, min: 0.04985390588392897, max: 0.131077928492583}
    robots: {mean: 20, sd: 0, median: 20, min: 20, max: 20}
    preys_present: {mean: 10, sd: 0, median: 10, min: 10, max: 10}
