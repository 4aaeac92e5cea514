"""swarmsense from Python (docs/python.md).

    import swarmsense
    exp = swarmsense.Experiment("configs/foraging/dynamic.yaml", overrides={"trial.steps": 200})
    out = exp.evaluate(genomes, generation=0)      # batch evaluation, as evolve scores it
    env = exp.parallel_env(seed=7, condition=0)    # PettingZoo's ParallelEnv shape
    env = exp.gym_env(seed=7)                      # Gymnasium's Env shape (one robot)

The compiled part is swarmsense._core (python/swarmsense_module.cc); the environments are
swarmsense.envs.
"""
from ._core import Experiment, InputError, Trial
from .envs import Box, GymEnv, ParallelEnv

__all__ = ["Experiment", "InputError", "Trial", "Box", "ParallelEnv", "GymEnv"]


def _parallel_env(self, seed=None, condition=0, genome=None, dtype="float32", trace=False,
                  render_size=(640, 480)):
    """Trial (seed, condition) in PettingZoo's ParallelEnv shape (swarmsense.envs.ParallelEnv)."""
    return ParallelEnv(self, seed=seed, condition=condition, genome=genome, dtype=dtype,
                       trace=trace, render_size=render_size)


def _gym_env(self, seed=None, condition=0, genome=None, dtype="float32", trace=False,
             render_size=(640, 480)):
    """Trial (seed, condition) of one robot in Gymnasium's Env shape (swarmsense.envs.GymEnv)."""
    return GymEnv(self, seed=seed, condition=condition, genome=genome, dtype=dtype,
                  trace=trace, render_size=render_size)


# the environments as methods of an experiment (exp.parallel_env(...), exp.gym_env(...))
Experiment.parallel_env = _parallel_env
Experiment.gym_env = _gym_env
