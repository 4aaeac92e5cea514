# swarmsense transfer-card: every pseudo-reality's draw (src/physics/pseudo_reality.h);
# transfer-card RUN_DIR --reality NAME re-runs one from this file
run: "/work/transfer-runs/experiment_b_powered/collective/run_1"
genome: "/work/transfer-runs/experiment_b_powered/collective/run_1/best.txt"
scenario: predator_prey
evolved_fidelity: kinematic
samples: 2  # per condition, the run's post-evaluation seeds
seed: 1  # of the realities' draws and the bootstrap
bootstrap_resamples: 2000
realities:
  - name: reality_01
    seed: 6341825104414095525
    mass_scale: 0.9690230928016585
    gain: 0.9690484670840687
    mismatch: -0.018383066805868757
    friction_scale: 1
    drag_scale: 1
    sensor_noise: 0.03482359702187102
    latency_steps: 0
  - name: reality_02
    seed: 9082863765607667250
    mass_scale: 1.1654992807934856
    gain: 1.0043623710737264
    mismatch: 0.016290831184549256
    friction_scale: 1
    drag_scale: 1
    sensor_noise: 0.024840377568784034
    latency_steps: 0
  - name: reality_03
    seed: 1309669189570108288
    mass_scale: 0.9978219801503129
    gain: 0.9349614370210367
    mismatch: 0.022687952642920145
    friction_scale: 1
    drag_scale: 1
    sensor_noise: 0.004807903114661999
    latency_steps: 0
  - name: reality_04
    seed: 668234349133339055
    mass_scale: 0.9915090033251435
    gain: 0.9006854043494062
    mismatch: 0.022141548363379365
    friction_scale: 1
    drag_scale: 1
    sensor_noise: 0.02205514193034084
    latency_steps: 1
  - name: reality_05
    seed: 7528798310530107721
    mass_scale: 1.0528221705433491
    gain: 0.955515622792523
    mismatch: -0.0034765703221129388
    friction_scale: 1
    drag_scale: 1
    sensor_noise: 0.010736927148549014
    latency_steps: 1
  - name: reality_06
    seed: 8825700585434195713
    mass_scale: 0.9743082053791957
    gain: 0.9687931860226655
    mismatch: 0.029733676517696067
    friction_scale: 1
    drag_scale: 1
    sensor_noise: 0.010730960565952753
    latency_steps: 0
  - name: reality_07
    seed: 17256487430395210093
    mass_scale: 1.0784584244811386
    gain: 1.0282065068851238
    mismatch: 0.03497589182189739
    friction_scale: 1
    drag_scale: 1
    sensor_noise: 0.0027867911506739176
    latency_steps: 1
  - name: reality_08
    seed: 7407208148050072312
    mass_scale: 0.8921431543830054
    gain: 1.0429789073675217
    mismatch: 0.04116071645335577
    friction_scale: 1
    drag_scale: 1
    sensor_noise: 0.03907373225405387
    latency_steps: 0
