# A faults file: only a `faults:` section, merged over a run's config by
#   swarmsense evaluate RUN_DIR --faults configs/faults/example.yaml
# (also replay, robustness, and a campaign setup's `faults: FILE`). The same section may sit in
# any config. Every key is optional; each shown here with an example value (the default, no
# fault, is given after "default"). Every fault is drawn from the trial's own seed, so a
# faulty trial replays exactly (src/faults/trial_faults.h).
faults:
  sensors:                      # the robots' physical sensors (network inputs in [0, 1])
    noise_sd: 0.05              # sd of Gaussian noise on every reading, every step (default 0)
    bias_sd: 0.02               # sd of a constant bias per sensor, drawn per trial (default 0)
    range_sd: 0.1               # sd of a per-trial error of each proximity sensor's range, as a
                                # fraction of it: a target looks as if the range were (1 + e) R
                                # (default 0)
    failure_probability: 0.1    # chance per trial that a sensor fails (default 0)
    failure_mode: dead          # dead: reads 0 | stuck: keeps the reading it had when it failed
    failure_time: 0             # s into the trial when failed sensors fail (default 0)
  robots:
    stop_fraction: 0.25         # this fraction of the swarm (rounded) stops moving, each robot
                                # at a random step of the trial (default 0)
    mute_fraction: 0.25         # this fraction stops sending and receiving messages, likewise
                                # (default 0)
  communication:
    loss: 0.1                   # chance that one receiver misses one message (default 0)
    range_sd: 0.5               # m, sd of the range of each message (default 0)
    delay: 1                    # extra control steps before a message arrives (default 0)
  actuators:
    wheel_noise: 0.05           # sd of the multiplicative wheel-speed noise (default: the
                                # scenario's robot.wheel_noise, 0.05)
    dead_wheel_probability: 0.05  # chance per robot and trial that one wheel never turns
                                  # (default 0)
