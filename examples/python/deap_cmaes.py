"""DEAP's CMA-ES evolving experiment A's controller through swarmsense's batch evaluation.

Every generation, DEAP's cma.Strategy proposes genomes; exp.evaluate scores them on that
generation's sample seeds (the seeds `swarmsense evolve` would give it), on the evaluator's
thread pool with the GIL released. Prints a line per generation, then checks what it can:
every fitness finite, and the best genome scoring the same again (an evaluation is a function of
the genome and the generation alone).

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/deap_cmaes.py \\
        configs/foraging/dynamic.yaml --generations 50 --population 20 --steps 1000

Needs python3-deap (scripts/setup.sh installs it).
"""
import argparse
import sys

import numpy as np

import swarmsense


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("config", help="an experiment A config, e.g. configs/foraging/dynamic.yaml")
    p.add_argument("--generations", type=int, default=50)
    p.add_argument("--population", type=int, default=20, help="CMA-ES's lambda")
    p.add_argument("--samples", type=int, default=3, help="trials per genome")
    p.add_argument("--steps", type=int, default=1000, help="control steps per trial")
    p.add_argument("--sigma", type=float, default=2.0, help="CMA-ES's initial step size")
    p.add_argument("--threads", type=int, default=0, help="0: the config's")
    p.add_argument("--seed", type=int, default=1, help="DEAP's (numpy's) random seed")
    return p.parse_args()


def main():
    args = parse_args()
    try:
        from deap import base, cma, creator
    except ImportError:
        print("deap_cmaes: DEAP is not installed (apt-get install python3-deap)", file=sys.stderr)
        return 77
    np.random.seed(args.seed)  # DEAP's CMA-ES draws from numpy's global generator
    exp = swarmsense.Experiment(args.config, overrides={"trial.steps": args.steps,
                                                        "evolution.samples": args.samples})
    creator.create("FitnessMax", base.Fitness, weights=(1.0,))
    creator.create("Individual", list, fitness=creator.FitnessMax)
    strategy = cma.Strategy(centroid=[0.0] * exp.genome_size, sigma=args.sigma,
                            lambda_=args.population)
    best, best_generation = None, -1
    print(f"{exp.scenario}/{exp.setup}: {exp.genome_size} genes, {args.population} genomes x "
          f"{args.samples} trials of {args.steps} steps per generation")
    for generation in range(args.generations):
        population = strategy.generate(creator.Individual)
        genomes = np.clip(np.array(population), -10, 10)  # every gene lives in [-10, 10]
        out = exp.evaluate(genomes, generation=generation, threads=args.threads)
        fitness = out["fitness"]
        if not np.all(np.isfinite(fitness)):
            print(f"deap_cmaes: generation {generation} has a fitness that is not finite", file=sys.stderr)
            return 1
        for individual, f in zip(population, fitness):
            individual.fitness.values = (float(f),)
        strategy.update(population)
        i = int(np.argmax(fitness))
        if best is None or fitness[i] > best[1]:
            best, best_generation = (genomes[i].copy(), float(fitness[i])), generation
        print(f"generation {generation}: best {fitness.max():.6g}  mean {fitness.mean():.6g}  "
              f"sigma {strategy.sigma:.4g}")
    # the best genome scores the same on its generation's seeds again
    again = exp.evaluate(best[0][None, :], generation=best_generation, threads=args.threads)
    if again["fitness"][0] != best[1]:
        print(f"deap_cmaes: the best genome scored {best[1]!r}, then {again['fitness'][0]!r}",
              file=sys.stderr)
        return 1
    print(f"best {best[1]!r} (generation {best_generation}), the same when evaluated again")
    return 0


if __name__ == "__main__":
    sys.exit(main())
