#!/bin/bash
# One swarmsense evolution over a SLURM allocation: 4 nodes x 1 task, 16 threads per task.
# Rank 0 runs the evolution and writes the run folder; ranks 1..4 (one per node) run its trials.
#   sbatch scripts/slurm/evolve.sbatch configs/predator_prey/collective.yaml runs/pp-collective
#   sbatch --nodes=2 --time=2:00:00 scripts/slurm/evolve.sbatch CONFIG RUN_DIR --generations 100
# Flags after RUN_DIR go to a new run's `evolve` (its scale, seed, ...). Submit the same command
# again after a time-out or a node failure: it resumes from the last complete generation
# (RUN_DIR/checkpoint.txt, whose config.yaml holds the scale) and ends with the same result.
# Needs SLURM's PMIx support for Open MPI (`srun --mpi=list` lists pmix); a worker that hangs
# ends the job after SWARMSENSE_MPI_TIMEOUT seconds of silence (default 60, --mpi-timeout).
#SBATCH --job-name=swarmsense
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=16
#SBATCH --time=24:00:00
#SBATCH --output=swarmsense-%j.out
set -euo pipefail

CONFIG=${1:?usage: sbatch evolve.sbatch CONFIG RUN_DIR [EVOLVE FLAGS]}
RUN_DIR=${2:?usage: sbatch evolve.sbatch CONFIG RUN_DIR [EVOLVE FLAGS]}
shift 2
BIN=${SWARMSENSE:-build/release/swarmsense}   # on a file system every node sees, like RUN_DIR
MPI=(--threads "$SLURM_CPUS_PER_TASK" --mpi --mpi-timeout "${SWARMSENSE_MPI_TIMEOUT:-60}")

# a new run, or the continuation of an interrupted one (its config.yaml is written first)
if [ -f "$RUN_DIR/config.yaml" ]; then
  ARGS=(evolve --resume "$RUN_DIR" "${MPI[@]}")
else
  ARGS=(evolve "$CONFIG" --out "$RUN_DIR" "$@" "${MPI[@]}")
fi
# one worker per node, plus rank 0 on the first node (it mostly sleeps: its waits do not spin)
srun --mpi=pmix --overcommit --ntasks=$((SLURM_NNODES + 1)) --distribution=block \
  --cpus-per-task="$SLURM_CPUS_PER_TASK" "$BIN" "${ARGS[@]}"
