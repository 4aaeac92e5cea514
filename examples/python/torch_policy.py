"""A PyTorch MLP controlling an experiment-B swarm through parallel_env, improved by a simple
evolution strategy (OpenAI-ES's antithetic Gaussian perturbations of the flat parameters).

Every predator runs the same MLP (observations -> tanh hidden layer -> sigmoid outputs, so each
action is in [0, 1] as a network output must be), batched over the swarm: one forward pass per
control step for all robots. A candidate's score is its trial's fitness (infos[...]["fitness"]
at the end, the sum of its rewards). Prints a line per generation, then checks what it can:
every score finite, each trial's rewards adding up to its fitness, the best parameters scoring
the same when run again.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/torch_policy.py \\
        configs/predator_prey/collective.yaml --generations 30 --pairs 8 --steps 500 \\
        --set arena.size=4

Needs python3-torch, which scripts/setup.sh does not install (about 110 packages and 470 MB);
without it the example says so and exits 77 (skipped).
"""
import argparse
import sys

import numpy as np

import swarmsense


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("config", help="an experiment B config, e.g. configs/predator_prey/collective.yaml")
    p.add_argument("--generations", type=int, default=30)
    p.add_argument("--pairs", type=int, default=8, help="antithetic pairs per generation")
    p.add_argument("--steps", type=int, default=500, help="control steps per trial")
    p.add_argument("--condition", type=int, default=0, help="which of exp.conditions")
    p.add_argument("--hidden", type=int, default=16, help="the MLP's hidden units")
    p.add_argument("--sigma", type=float, default=0.1, help="perturbation size")
    p.add_argument("--rate", type=float, default=0.05, help="learning rate")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="a config key set on top of the file, e.g. arena.size=4 (repeatable)")
    return p.parse_args()


def run_trial(env, policy, torch, seed):
    """One trial of the policy on every robot: (fitness, sum of rewards)."""
    observations, _ = env.reset(seed=seed)
    total = 0.0
    while env.agents:
        agents = env.agents
        with torch.no_grad():
            x = torch.from_numpy(np.stack([observations[a] for a in agents]))
            y = policy(x).double().numpy()
        observations, rewards, _, _, infos = env.step({a: y[i] for i, a in enumerate(agents)})
        total += rewards[agents[0]]
    return infos[agents[0]]["fitness"], total


def main():
    args = parse_args()
    try:
        import torch
        from torch.nn.utils import parameters_to_vector, vector_to_parameters
    except ImportError:
        print("torch_policy: skipped: PyTorch is not installed (apt-get install python3-torch)")
        return 77
    torch.manual_seed(args.seed)
    rng = np.random.default_rng(args.seed)
    overrides = dict(item.split("=", 1) for item in args.set)
    overrides["trial.steps"] = args.steps
    exp = swarmsense.Experiment(args.config, overrides=overrides)
    env = exp.parallel_env(condition=args.condition)
    inputs, outputs = len(env.observation_names), len(env.action_names)
    policy = torch.nn.Sequential(torch.nn.Linear(inputs, args.hidden), torch.nn.Tanh(),
                                 torch.nn.Linear(args.hidden, outputs), torch.nn.Sigmoid())
    theta = parameters_to_vector(policy.parameters()).detach().double().numpy()
    print(f"{exp.scenario}/{exp.setup}, {exp.conditions[args.condition]}: {len(env.possible_agents)} "
          f"predators, an MLP of {theta.size} parameters, {2 * args.pairs} trials of {args.steps} steps "
          f"per generation")

    def score(params, seed):
        vector_to_parameters(torch.from_numpy(params).float(), policy.parameters())
        fitness, total = run_trial(env, policy, torch, seed)
        if not np.isfinite(fitness) or abs(total - fitness) > 1e-9 * max(1.0, abs(fitness)):
            raise SystemExit(f"torch_policy: fitness {fitness!r}, rewards adding up to {total!r}")
        return fitness

    best = (theta.copy(), -np.inf, 0)  # parameters, fitness, trial seed
    for generation in range(args.generations):
        seed = 1000 + generation  # every candidate of a generation on the same trial
        noise = rng.standard_normal((args.pairs, theta.size))
        candidates = np.concatenate([theta + args.sigma * noise, theta - args.sigma * noise])
        scores = np.array([score(c, seed) for c in candidates])
        if scores.max() > best[1]:
            best = (candidates[np.argmax(scores)].copy(), scores.max(), seed)
        # the antithetic estimate of the fitness gradient, one step up it
        plus, minus = scores[:args.pairs], scores[args.pairs:]
        theta = theta + args.rate / (2 * args.pairs * args.sigma) * ((plus - minus) @ noise)
        print(f"generation {generation}: best {scores.max():.6g}  mean {scores.mean():.6g}")
    again = score(best[0], best[2])
    if again != best[1]:
        raise SystemExit(f"torch_policy: the best parameters scored {best[1]!r}, then {again!r}")
    print(f"best {best[1]!r}, the same when run again")
    return 0


if __name__ == "__main__":
    sys.exit(main())
