"""The step-by-step interface is complete (issue 33, part 4): parallel_env driven by a numpy
CTRNN written here from SPEC's equations (sharing no code with src/control), with an evolved
genome of a committed run of experiments A, B and C, reproduces `swarmsense replay --seed S
--sample K`'s fitness, terms and trace (every column of every row) to 1e-9, and the
observations it hands out are the trace's network inputs.

SWARMSENSE_BINARY: the swarmsense command; SWARMSENSE_SOURCE: the source tree;
SWARMSENSE_TMP: a folder for the short configs and traces.
"""
import csv
import os
import re
import subprocess
import unittest

import numpy as np

import swarmsense

BIN = os.environ["SWARMSENSE_BINARY"]
SRC = os.environ["SWARMSENSE_SOURCE"]
TMP = os.environ["SWARMSENSE_TMP"]
TOLERANCE = 1e-9

# (name, committed run, seed, condition, keys set in its config): short trials, the test takes
# seconds; B in a 4 m arena with 2 m eyes (as the golden hashes make it eventful), so that
# predators see, chase and catch preys within its 150 steps
CASES = [
    ("A", "results/experiment_a_powered/dynamic_h3/run_4", 424242, 0, {"trial.steps": 200}),
    ("B", "results/experiment_b_powered/collective/run_1", 99, 1,
     {"trial.steps": 150, "arena.size": 4, "sensors.eyes.range": 2}),
    ("C", "results/experiment_c_powered/collective/run_1", 5, 0, {"trial.steps": 100}),
]
# where robot 0's inputs start in a trace row (each scenario's TraceColumns): after A's 11
# columns step .. closest_prey, B's 9 step .. wheel_right, C's 12 step .. memory entries
FIRST_INPUT_COLUMN = {"A": 11, "B": 9, "C": 12}


def sigmoid(x):
    return 1.0 / (1.0 + np.exp(-x))


class NumpyCtrnn:
    """SPEC section 1 for R robots at once (one row per robot):
    tau_i dH_i/dt = -H_i + sum_j w_ji I_j + sum_k w_ki Z(H_k + beta_k), an Euler step of 0.2 per
    control step from states 0, all terms from the old states; o = Z(sum_k w_ko Z(H_k + beta_k)
    + beta_o); Z(x) = 1 / (1 + e^-x). Genome: [in x hid, row i = hidden i] [hid x hid]
    [hid beta] [hid tau genes: tau = 10^(-1 + 2.5 (g + 10) / 20)] [hid x out] [out beta_o]
    [extra genes]. Sums are taken term by term in that order."""

    def __init__(self, genome, inputs, hidden, outputs, robots, euler_step):
        genes = np.asarray(genome, dtype=np.float64)
        at = 0

        def take(n):
            nonlocal at
            part = genes[at:at + n]
            at += n
            return part

        self.w_in = take(inputs * hidden).reshape(hidden, inputs)
        self.w_hh = take(hidden * hidden).reshape(hidden, hidden)
        self.beta = take(hidden)
        self.tau = 10.0 ** (-1.0 + 2.5 * (take(hidden) + 10.0) / 20.0)
        self.w_out = take(hidden * outputs).reshape(outputs, hidden)
        self.beta_out = take(outputs)
        self.euler_step = euler_step
        self.h = np.zeros((robots, hidden))

    def step(self, inputs):
        z = sigmoid(self.h + self.beta)
        dh = -self.h
        for j in range(self.w_in.shape[1]):
            dh = dh + self.w_in[:, j] * inputs[:, j:j + 1]
        for k in range(self.w_hh.shape[1]):
            dh = dh + self.w_hh[:, k] * z[:, k:k + 1]
        self.h = self.h + self.euler_step / self.tau * dh
        z = sigmoid(self.h + self.beta)
        total = np.zeros((self.h.shape[0], self.w_out.shape[0]))
        for k in range(self.w_out.shape[1]):
            total = total + self.w_out[:, k] * z[:, k:k + 1]
        return sigmoid(total + self.beta_out)


def read_genome(path):
    """The genes of a genome file: the "index value" lines after "genes: N"."""
    with open(path) as f:
        lines = f.read().splitlines()
    start = next(i for i, l in enumerate(lines) if l.startswith("genes:"))
    return np.array([float(l.split("#")[0].split()[1]) for l in lines[start + 1:] if l.strip()])


def set_key(text, key, value):
    """`text` (a config.yaml: a map per line, two spaces per level) with key.path set to value."""
    path, lines, done = key.split("."), text.split("\n"), False
    at = []  # the keys above the current line
    for i, line in enumerate(lines):
        m = re.match(r"( *)([A-Za-z_]+):(.*)$", line)
        if not m:
            continue
        depth = len(m.group(1)) // 2
        at = at[:depth] + [m.group(2)]
        if at == path:
            lines[i] = f"{m.group(1)}{m.group(2)}: {value}"
            done = True
    assert done, f"no {key} in the config"
    return "\n".join(lines)


def short_config(run, keys, name):
    """The run's config.yaml with `keys` set, and its CTRNN's Euler step."""
    with open(os.path.join(run, "config.yaml")) as f:
        text = f.read()
    for key, value in keys.items():
        text = set_key(text, key, value)
    # the thesis' equations: no accumulated outputs, an Euler step read from the config
    assert re.search(r"(?m)^  output_accumulation: false$", text), run
    euler = float(re.search(r"(?m)^  euler_step: (\S+)$", text).group(1))
    path = os.path.join(TMP, f"{name}.yaml")
    with open(path, "w") as f:
        f.write(text)
    return path, euler


def replay(run, config, seed, condition, name):
    """`swarmsense replay`'s printed result (fitness and terms by name) and trace rows."""
    trace = os.path.join(TMP, f"{name}_trace.csv")
    out = subprocess.run([BIN, "replay", run, "--config", config, "--seed", str(seed),
                          "--sample", str(condition), "--trace", trace],
                         check=True, capture_output=True, text=True).stdout
    words = out.splitlines()[0].split()
    printed = {words[i]: float(words[i + 1]) for i in range(2, len(words) - 1, 2)}
    assert words[0] == "seed" and int(words[1]) == seed, out
    with open(trace, newline="") as f:
        rows = list(csv.reader(f))
    return printed, rows[0], np.array([[float(v) for v in row] for row in rows[1:]])


class ParityTest(unittest.TestCase):
    def check(self, name, run_dir, seed, condition, keys):
        run = os.path.join(SRC, run_dir)
        steps = keys["trial.steps"]
        config, euler = short_config(run, keys, name)
        genome = read_genome(os.path.join(run, "best.txt"))
        printed, columns, want = replay(run, config, seed, condition, name)

        exp = swarmsense.Experiment(config)
        env = exp.parallel_env(seed=seed, condition=condition, genome=genome, dtype="float64",
                               trace=True)
        self.assertEqual(env.trace_columns, columns)
        observations, infos = env.reset()
        agents = env.possible_agents
        inputs, outputs = len(env.observation_names), len(env.action_names)
        hidden = env._trial.hidden
        net = NumpyCtrnn(genome, inputs, hidden, outputs, len(agents), euler)
        seen, total_reward = [], 0.0
        while env.agents:
            x = np.stack([observations[a] for a in agents])
            seen.append(x[0].copy())
            y = net.step(x)
            observations, rewards, terminations, truncations, infos = env.step(
                {a: y[i] for i, a in enumerate(agents)})
            total_reward += rewards[agents[0]]
        got = env.trace()

        # the whole trial, ended by its time limit
        self.assertEqual(got.shape, want.shape)
        self.assertEqual(got.shape[0], steps)
        self.assertTrue(all(truncations.values()) and not any(terminations.values()))
        # the trace, every column of every row
        difference = np.abs(got - want)
        worst = np.unravel_index(np.argmax(difference), difference.shape)
        print(f"\n{name}: {len(agents)} robots x {steps} steps, largest trace difference "
              f"{difference.max():.3g} (step {worst[0] + 1}, {columns[worst[1]]}); "
              f"fitness {infos[agents[0]]['fitness']!r} vs replay's {printed['fitness']!r}")
        np.testing.assert_allclose(got, want, rtol=0, atol=TOLERANCE)
        # the trial was eventful (A's robot ate 3 preys; B's eyes and C's sensors read something)
        self.assertGreater(printed["fitness"], 0)
        # the result as replay prints it, term by term, and the rewards adding up to it
        info = infos[agents[0]]
        self.assertEqual(set(printed), {"fitness", *exp.term_names})
        for key, value in printed.items():
            self.assertAlmostEqual(info[key], value, delta=TOLERANCE, msg=f"{name} {key}")
        self.assertAlmostEqual(total_reward, printed["fitness"], delta=TOLERANCE)
        # the observations handed out were the network inputs the trace shows (robot 0)
        first_input = FIRST_INPUT_COLUMN[name]
        np.testing.assert_allclose(np.array(seen), want[:, first_input:first_input + inputs],
                                   rtol=0, atol=TOLERANCE)
        return env

    def test_experiment_a(self):
        self.check(*CASES[0])

    def test_experiment_b(self):
        env = self.check(*CASES[1])
        self.assertEqual(env.experiment.conditions[1], env._trial.condition_name)

    def test_experiment_c(self):
        self.check(*CASES[2])


if __name__ == "__main__":
    unittest.main()
