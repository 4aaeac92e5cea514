"""The environments' shapes (PettingZoo's ParallelEnv, Gymnasium's Env), rendering and
refusals, on short trials of experiments A and B (the repository's configs).

SWARMSENSE_SOURCE: the source tree.
"""
import os
import unittest

import numpy as np

import swarmsense

SRC = os.environ["SWARMSENSE_SOURCE"]
A = os.path.join(SRC, "configs/foraging/dynamic.yaml")
B = os.path.join(SRC, "configs/predator_prey/collective.yaml")


def half(env):
    """Every agent's outputs all 0.5: wheels still, nothing switched on."""
    return {a: np.full(len(env.action_names), 0.5) for a in env.agents}


class ParallelEnvTest(unittest.TestCase):
    def setUp(self):
        self.exp = swarmsense.Experiment(B, overrides={"trial.steps": 5})

    def test_shapes(self):
        # condition 1 of B: "5 robots, 5 preys", each predator 2 wheel outputs
        env = self.exp.parallel_env(seed=3, condition=1)
        self.assertEqual(env.possible_agents, [f"predator_{i}" for i in range(5)])
        self.assertEqual(env.agents, [])  # until reset
        self.assertEqual(env.action_names, ["left", "right"])
        space = env.observation_space("predator_2")
        self.assertEqual(space.shape, (len(env.observation_names),))
        self.assertEqual(space.dtype, np.float32)
        self.assertEqual((float(space.low[0]), float(space.high[0])), (0.0, 1.0))
        self.assertEqual(env.action_space("predator_0").shape, (2,))
        observations, infos = env.reset()
        self.assertEqual(env.agents, env.possible_agents)
        self.assertEqual(set(observations), set(env.agents))
        self.assertEqual(observations["predator_4"].dtype, np.float32)
        self.assertEqual(observations["predator_4"].shape, space.shape)
        self.assertTrue(all(space.contains(o) for o in observations.values()))
        self.assertEqual(infos["predator_0"]["fitness"], 0.0)
        self.assertEqual(set(infos["predator_0"]), {"fitness", "step", *self.exp.term_names})

    def test_a_trial_to_its_end(self):
        env = self.exp.parallel_env(seed=3, condition=1)
        env.reset()
        for step in range(1, 6):
            observations, rewards, terminations, truncations, infos = env.step(half(env))
            self.assertEqual(infos["predator_1"]["step"], step)
            # the time limit ends the trial: truncated after step 5, never terminated
            self.assertEqual(set(truncations.values()), {step == 5})
            self.assertEqual(set(terminations.values()), {False})
        self.assertEqual(env.agents, [])
        with self.assertRaises(RuntimeError):
            env.step({})
        # reset() runs the same trial again, reset(seed) another one
        first, _ = env.reset()
        again, _ = env.reset()
        np.testing.assert_array_equal(first["predator_0"], again["predator_0"])
        self.assertEqual(env.seed, 3)
        env.reset(seed=4)
        self.assertEqual(env.seed, 4)

    def test_seed_none_is_replay_s_default(self):
        # replay RUN --sample 1 takes post-evaluation sample 1's seed: the same trial
        default = self.exp.parallel_env(condition=1)
        mine = swarmsense.Trial(self.exp, condition=1)
        self.assertEqual(default.seed, mine.seed)
        self.assertNotEqual(self.exp.parallel_env(condition=0).seed, default.seed)

    def test_refusals(self):
        env = self.exp.parallel_env(seed=3, condition=1)
        env.reset()
        actions = half(env)
        actions["predator_3"] = np.array([0.5, 1.5])
        with self.assertRaises(swarmsense.InputError) as caught:
            env.step(actions)
        self.assertIn("right of predator_3 is 1.5", str(caught.exception))
        del actions["predator_3"]
        with self.assertRaises(swarmsense.InputError) as caught:
            env.step(actions)
        self.assertIn("no entry for predator_3", str(caught.exception))
        actions["predator_3"] = np.array([0.5, 0.5, 0.5])
        with self.assertRaises(swarmsense.InputError) as caught:
            env.step(actions)
        self.assertIn("takes 2 values (left, right)", str(caught.exception))
        actions["predator_3"] = np.array([0.5, float("nan")])
        with self.assertRaises(swarmsense.InputError):
            env.step(actions)
        # nothing was stepped by the refused calls
        self.assertEqual(env.step_count, 0)
        with self.assertRaises(swarmsense.InputError) as caught:
            self.exp.parallel_env(condition=len(self.exp.conditions))
        self.assertIn(f"0..{len(self.exp.conditions) - 1}", str(caught.exception))
        with self.assertRaises(swarmsense.InputError):
            self.exp.parallel_env(dtype="int8")
        with self.assertRaises(swarmsense.InputError):
            env.observation_space("prey_0")
        with self.assertRaises(swarmsense.InputError) as caught:
            self.exp.gym_env(condition=1)
        self.assertIn("use parallel_env", str(caught.exception))

    def test_render(self):
        env = self.exp.parallel_env(seed=3, condition=1, render_size=(96, 64))
        env.reset()
        image = env.render()
        self.assertEqual(image.shape, (64, 96, 3))
        self.assertEqual(image.dtype, np.uint8)
        # a picture, not a blank: the floor, the walls and robots differ in colour
        self.assertGreater(len(np.unique(image.reshape(-1, 3), axis=0)), 10)


class ThreadsTest(unittest.TestCase):
    def test_environments_on_threads_run_their_own_trials(self):
        # two environments of one experiment stepped at once on two threads (the GIL released
        # while they step) end as they do one after the other
        import threading
        exp = swarmsense.Experiment(B, overrides={"trial.steps": 20, "arena.size": 4})

        def run(seed, out):
            env = exp.parallel_env(seed=seed, condition=0, trace=True)
            env.reset()
            rng = np.random.default_rng(seed)
            while env.agents:
                *_, infos = env.step({a: rng.uniform(0, 1, 2) for a in env.agents})
            out[seed] = env.trace()

        alone, together = {}, {}
        for seed in (1, 2):
            run(seed, alone)
        threads = [threading.Thread(target=run, args=(seed, together)) for seed in (1, 2)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        for seed in (1, 2):
            np.testing.assert_array_equal(together[seed], alone[seed])
        self.assertEqual(alone[1].shape, (20, len(exp.parallel_env().trace_columns)))
        self.assertFalse(np.array_equal(alone[1], alone[2]))


class GymEnvTest(unittest.TestCase):
    def test_one_robot(self):
        exp = swarmsense.Experiment(A, overrides={"trial.steps": 3})
        env = exp.gym_env(seed=11)
        # experiment A's dynamic setup: 8 inputs (4 prey sensors, 4 wall sensors), 5 outputs
        self.assertEqual(env.observation_space.shape, (8,))
        self.assertEqual(env.action_space.shape, (5,))
        self.assertEqual(env.action_names, ["left", "right", "actuator", "range", "opening"])
        observation, info = env.reset(seed=11)
        self.assertEqual(observation.shape, (8,))
        total = 0.0
        for _ in range(3):
            observation, reward, terminated, truncated, info = env.step(np.full(5, 0.5))
            total += reward
        self.assertTrue(truncated)
        self.assertFalse(terminated)
        self.assertEqual(info["step"], 3)
        self.assertAlmostEqual(total, info["fitness"], delta=1e-12)


if __name__ == "__main__":
    unittest.main()
