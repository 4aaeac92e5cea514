"""The thesis' published results (Rodrigues 2015; /work/shared/SPEC.md, sections 3-5).

Each entry: (scenario, variant, hidden neurons or None for any) -> fitness and task count as
(mean, sd) of the best controllers in post-evaluation, and where the numbers come from.
"""

import os

RESULTS = {
    ("foraging", "dynamic", "3"): {"fitness": (25.06, 2.27), "task": (25.00, 2.29), "source": "ch. 3.3.1"},
    ("foraging", "fixed", "6"): {"fitness": (23.35, 1.07), "task": (23.27, 1.07), "source": "ch. 3.3.1"},
    ("foraging", "genome", "6"): {"fitness": (23.40, 0.88), "task": (23.33, 0.897), "source": "ch. 3.3.1"},
    ("predator_prey", "collective", None): {"fitness": (0.43, 0.24), "task": (5.36, 2.92), "source": "Table 4.1"},
    ("predator_prey", "onboard", None): {"fitness": (0.12, 0.04), "task": (1.61, 0.51), "source": "Table 4.1"},
    ("predator_prey", "ideal", None): {"fitness": (0.72, 0.07), "task": (8.81, 0.84), "source": "Table 4.1"},
    ("nest_foraging", "collective", None): {"fitness": (9.65, 1.23), "task": None, "source": "Table 4.2"},
    ("nest_foraging", "onboard", None): {"fitness": (6.47, 0.64), "task": None, "source": "Table 4.2"},
    ("nest_foraging", "ideal", None): {"fitness": (37.84, 1.65), "task": None, "source": "Table 4.2"},
}

# Results of a best controller post-evaluated in another config (`swarmsense evaluate RUN
# --config FILE`, evaluation_<stem>.csv): (scenario, variant, config stem) -> task count
# (mean, sd or None) and where it comes from
OTHER_CONFIG_RESULTS = {
    ("predator_prey", "collective", "scaled"): {
        "task": (44.6, None),
        "source": "ch. 4.2.2: 100 robots, 50 preys, 22.3 m arena, 500 s (14.8 in 20 x 10)"},
}

# the thesis' claims about pairs of variants: (scenario, better, worse) -> text
CLAIMS = {
    ("foraging", "dynamic", "fixed"): "dynamic > fixed, p < 0.05",
    ("foraging", "dynamic", "genome"): "dynamic > genome-encoded, p < 0.05",
    ("predator_prey", "collective", "onboard"): "collective > onboard",
    ("predator_prey", "ideal", "collective"): "ideal > collective",
    ("nest_foraging", "collective", "onboard"): "collective > onboard",
    ("nest_foraging", "ideal", "collective"): "ideal > collective",
}

# the mean gap between sensor range and distance to the closest prey (Figure 3.4), m
RANGE_GAP_M = 0.112


def is_thesis_setup(setup):
    """Whether a setup is one of the thesis' (no campaign override beyond the scale: not a
    heterogeneous swarm, a scanner, fused estimates...)."""
    return not getattr(setup, "own_keys", [])


def thesis_result(setup):
    """The thesis' result for a setup (foraging: only at the thesis' hidden count), or None;
    None for a setup of ours (is_thesis_setup)."""
    if not is_thesis_setup(setup):
        return None
    return RESULTS.get((setup.scenario, setup.variant, setup.hidden)) or RESULTS.get(
        (setup.scenario, setup.variant, None))


def thesis_other_config_result(setup, stem):
    """The thesis' result for a setup post-evaluated in config `stem`: OTHER_CONFIG_RESULTS,
    else the setup's own result when the config is the setup's own (e.g. at the thesis' trial
    length), else None; None for a setup of ours (is_thesis_setup)."""
    if not is_thesis_setup(setup):
        return None
    own = os.path.splitext(os.path.basename(setup.config))[0]
    return OTHER_CONFIG_RESULTS.get((setup.scenario, setup.variant, stem)) or (
        thesis_result(setup) if stem == own else None)


def thesis_claim(setup_a, setup_b):
    """The thesis' claim about two setups' variants, whichever order, or ''; '' when either is
    a setup of ours (is_thesis_setup)."""
    if setup_a.scenario != setup_b.scenario or not (is_thesis_setup(setup_a) and is_thesis_setup(setup_b)):
        return ""
    key = (setup_a.scenario, setup_a.variant, setup_b.variant)
    reverse = (setup_a.scenario, setup_b.variant, setup_a.variant)
    return CLAIMS.get(key) or CLAIMS.get(reverse) or ""


# The thesis' protocol per scenario (SPEC.md sections 2-5): genomes per generation,
# generations, samples per genome, trial length in control steps of 0.1 s, evolutionary runs
# per setup, post-evaluation samples of each best genome (experiment B: 100 per combination
# of robots x preys, 9 combinations)
SCALE = {
    "foraging": {"experiment": "A (ch. 3)", "population": 100, "generations": 1000,
                 "samples": 10, "steps": 3000, "control_dt": 0.1, "runs": 30,
                 "post_samples": 100},
    "predator_prey": {"experiment": "B (ch. 4.2)", "population": 100, "generations": 500,
                      "samples": 9, "steps": 5000, "control_dt": 0.1, "runs": 20,
                      "post_samples": 900},
    "nest_foraging": {"experiment": "C (ch. 4.3)", "population": 100, "generations": 500,
                      "samples": 30, "steps": 5000, "control_dt": 0.1, "runs": 30,
                      "post_samples": 100},
}


def thesis_scale(scenario):
    """The thesis' protocol for a scenario (SCALE), or None."""
    return SCALE.get(scenario)


def thesis_trial_seconds(scenario):
    """The thesis' trial length in seconds for a scenario, or None."""
    scale = SCALE.get(scenario)
    return scale["steps"] * scale["control_dt"] if scale else None
