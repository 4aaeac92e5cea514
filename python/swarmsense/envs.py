"""Environments over a swarmsense trial (docs/python.md): PettingZoo's ParallelEnv shape for a
swarm, Gymnasium's Env shape for one robot.

Each robot is an agent ("robot_0", "predator_3", "drone_1": the scenario's kind of robot and
its index). An observation is the robot's network inputs, in the network's order
(env.observation_names); an action is its network outputs in [0, 1] (env.action_names),
exactly what its CTRNN would emit. Given the outputs of the trial's own networks, the trial is
`swarmsense replay --seed S --sample K`'s bit for bit (seed S, condition K % conditions).

The reward of a step is the fitness it added (the same for every agent: the swarm shares one
fitness), so the rewards of a trial add up to its fitness; infos[agent] holds "fitness" (the
trial's fitness so far, as replay reports it at the end), every fitness term by name, "step",
and "failure" when the simulation went bad. The trial ends truncated after its last step
(the config's trial.steps), or terminated when the simulation goes bad (fitness then the
scenario's worst, as evolve scores a failed trial).

PettingZoo and Gymnasium are not needed: their base classes (pettingzoo.ParallelEnv,
gymnasium.Env) and gymnasium.spaces.Box are used when they can be imported, else classes of the
same shape.
"""
import numpy as np

from ._core import InputError, Trial

try:  # the base classes only when installed
    from pettingzoo import ParallelEnv as _ParallelBase
except ImportError:
    _ParallelBase = object
try:
    import gymnasium as _gymnasium
    _GymBase = _gymnasium.Env
except ImportError:
    _gymnasium = None
    _GymBase = object

_DTYPES = (np.dtype(np.float32), np.dtype(np.float64))


class Box:
    """A box of values in [low, high] (gymnasium.spaces.Box's shape: low, high, shape, dtype,
    sample, contains, seed)."""

    def __init__(self, low, high, shape, dtype=np.float32):
        self.dtype = np.dtype(dtype)
        self.shape = tuple(int(n) for n in shape)
        self.low = np.full(self.shape, low, dtype=self.dtype)
        self.high = np.full(self.shape, high, dtype=self.dtype)
        self._rng = np.random.default_rng()

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        return self._rng.uniform(self.low, self.high).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype)
                and bool(np.all(x >= self.low)) and bool(np.all(x <= self.high)))

    __contains__ = contains

    def __eq__(self, other):
        return (isinstance(other, Box) and self.shape == other.shape and self.dtype == other.dtype
                and np.array_equal(self.low, other.low) and np.array_equal(self.high, other.high))

    def __repr__(self):
        return f"Box(0.0, 1.0, {self.shape}, {self.dtype})"


def _box(size, dtype):
    """A [0, 1] box of `size` values: gymnasium's when installed, else Box."""
    if _gymnasium is not None:
        return _gymnasium.spaces.Box(low=0.0, high=1.0, shape=(size,), dtype=dtype)
    return Box(0.0, 1.0, (size,), dtype)


def _dtype(dtype):
    """float32 (the default) or float64 (exact: the inputs as the network reads them)."""
    d = np.dtype(dtype)
    if d not in _DTYPES:
        raise InputError(f"dtype must be float32 or float64, got {d}")
    return d


class ParallelEnv(_ParallelBase):
    """One trial of an experiment in PettingZoo's ParallelEnv shape (see the module's text).

    experiment: a swarmsense.Experiment; seed: the trial's seed (None: the one `replay --sample
    condition` uses); condition: which of exp.conditions; genome: the genome whose extra genes
    the task reads (e.g. genome-encoded sensor limits; zeros when None; its network is not
    used); dtype: of observations and spaces, float32 or float64 (exact inputs); trace: keep a
    `replay --trace` row after every step (env.trace()); render_size: render()'s (width, height).
    """

    metadata = {"render_modes": ["rgb_array"], "name": "swarmsense_v0", "is_parallelizable": True,
                "render_fps": 10}

    def __init__(self, experiment, seed=None, condition=0, genome=None, dtype="float32",
                 trace=False, render_size=(640, 480)):
        self.dtype = _dtype(dtype)
        self._trial = Trial(experiment, seed=seed, condition=condition, genome=genome,
                            exact=self.dtype == np.float64, trace=trace)
        self.experiment = experiment
        self.render_mode = "rgb_array"
        self.render_size = tuple(render_size)
        self.metadata = dict(self.metadata, render_fps=round(1 / self._trial.control_dt))
        self.possible_agents = list(self._trial.agents)
        self.agents = []  # until reset()
        self.observation_names = list(self._trial.observation_names)
        self.action_names = list(self._trial.action_names)
        self.term_names = list(self._trial.term_names)
        self.observation_spaces = {a: _box(len(self.observation_names), self.dtype)
                                   for a in self.possible_agents}
        self.action_spaces = {a: _box(len(self.action_names), self.dtype)
                              for a in self.possible_agents}
        self._fitness = 0.0

    # the trial
    @property
    def seed(self):
        return self._trial.seed

    @property
    def condition(self):
        return self._trial.condition

    @property
    def steps(self):
        """Control steps of a whole trial (the config's trial.steps)."""
        return self._trial.steps

    @property
    def step_count(self):
        """Control steps done."""
        return self._trial.step_count

    @property
    def num_agents(self):
        return len(self.agents)

    @property
    def max_num_agents(self):
        return len(self.possible_agents)

    @property
    def unwrapped(self):
        return self

    def observation_space(self, agent):
        return self.observation_spaces[self._known(agent)]

    def action_space(self, agent):
        return self.action_spaces[self._known(agent)]

    def reset(self, seed=None, options=None):
        """Begins the trial again (seed None: the same seed); (observations, infos)."""
        observations = self._trial.reset(seed)
        self.agents = list(self.possible_agents)
        fitness, terms, failure = self._trial.result()
        self._fitness = fitness
        info = self._info(fitness, terms, failure)
        return ({a: observations[i] for i, a in enumerate(self.agents)},
                {a: dict(info) for a in self.agents})

    def step(self, actions):
        """One control step on every agent's network outputs;
        (observations, rewards, terminations, truncations, infos)."""
        if not self.agents:
            raise RuntimeError("no trial under way: reset() the environment first")
        count = len(self.action_names)
        outputs = np.empty((len(self.agents), count))
        for i, agent in enumerate(self.agents):
            if agent not in actions:
                raise InputError(f"actions has no entry for {agent}: give one for each of "
                                 f"env.agents ({', '.join(self.agents)})")
            action = np.asarray(actions[agent], dtype=np.float64)
            if action.shape != (count,):
                raise InputError(f"the action of {agent} has shape {action.shape}; it takes "
                                 f"{count} values ({', '.join(self.action_names)})")
            outputs[i] = action
        if len(actions) != len(self.agents):
            unknown = sorted(set(actions) - set(self.agents))
            raise InputError(f"actions for unknown agents {unknown}; the agents are {self.agents}")
        observations, over = self._trial.step(outputs)
        fitness, terms, failure = self._trial.result()
        reward = fitness - self._fitness
        self._fitness = fitness
        info = self._info(fitness, terms, failure)
        agents = self.agents
        if over:
            self.agents = []
        return ({a: observations[i] for i, a in enumerate(agents)},
                {a: reward for a in agents},
                {a: bool(failure) for a in agents},
                {a: over and not failure for a in agents},
                {a: dict(info) for a in agents})

    def render(self):
        """The episode drawn off screen (OSMesa): an RGB array (height, width, 3), uint8."""
        return self._trial.render(*self.render_size)

    def close(self):
        pass

    # beyond PettingZoo: what replay writes
    @property
    def trace_columns(self):
        return list(self._trial.trace_columns)

    def trace(self):
        """The `replay --trace` rows of the steps so far (trace=True): (steps, columns)."""
        return self._trial.trace()

    def _info(self, fitness, terms, failure):
        info = {"fitness": fitness, "step": self._trial.step_count}
        info.update(zip(self.term_names, terms.tolist()))
        if failure:
            info["failure"] = failure
        return info

    def _known(self, agent):
        if agent not in self.observation_spaces:
            raise InputError(f"no agent {agent!r}; the agents are {self.possible_agents}")
        return agent


class GymEnv(_GymBase):
    """One robot's trial in Gymnasium's Env shape: ParallelEnv's, for its single agent (the
    arguments are ParallelEnv's). Refuses a condition with more than one robot."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, experiment, seed=None, condition=0, genome=None, dtype="float32",
                 trace=False, render_size=(640, 480)):
        self.env = ParallelEnv(experiment, seed=seed, condition=condition, genome=genome,
                               dtype=dtype, trace=trace, render_size=render_size)
        if len(self.env.possible_agents) != 1:
            raise InputError(f"gym_env is for one robot, but condition {condition} has "
                             f"{len(self.env.possible_agents)}: use parallel_env")
        self.agent = self.env.possible_agents[0]
        self.observation_space = self.env.observation_space(self.agent)
        self.action_space = self.env.action_space(self.agent)
        self.observation_names = self.env.observation_names
        self.action_names = self.env.action_names
        self.render_mode = "rgb_array"
        self.metadata = dict(self.metadata, render_fps=self.env.metadata["render_fps"])

    def reset(self, *, seed=None, options=None):
        """Begins the trial again (seed None: the same seed); (observation, info)."""
        if _gymnasium is not None:
            super().reset(seed=seed)  # seeds gymnasium's np_random
        observations, infos = self.env.reset(seed=seed)
        return observations[self.agent], infos[self.agent]

    def step(self, action):
        """(observation, reward, terminated, truncated, info)."""
        o, r, te, tr, i = self.env.step({self.agent: action})
        a = self.agent
        return o[a], r[a], te[a], tr[a], i[a]

    @property
    def unwrapped(self):
        return self

    def render(self):
        return self.env.render()

    def close(self):
        self.env.close()

    def trace(self):
        return self.env.trace()
