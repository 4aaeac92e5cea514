#!/bin/bash
# One swarmsense evolution over a SLURM allocation: 4 nodes x 1 task, 16 threads per task.
# Rank 0 runs the evolution and writes the run folder; ranks 1..4 (one per node) run its trials.
#   sbatch scripts/slurm/evolve.sbatch configs/predator_prey/collective.yaml runs/pp-collective
# Resubmit the same command after a time-out or a node failure: it resumes from the last
# complete generation (RUN_DIR/checkpoint.txt) and ends with the same result.
#SBATCH --job-name=swarmsense
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=16
#SBATCH --time=24:00:00
#SBATCH --output=swarmsense-%j.out
set -euo pipefail

CONFIG=${1:?usage: sbatch evolve.sbatch CONFIG RUN_DIR}
RUN_DIR=${2:?usage: sbatch evolve.sbatch CONFIG RUN_DIR}
BIN=${SWARMSENSE:-build/release/swarmsense}   # on a file system every node sees, like RUN_DIR

# a new run, or the continuation of an interrupted one
if [ -f "$RUN_DIR/checkpoint.txt" ]; then
  ARGS=(evolve --resume "$RUN_DIR" --threads "$SLURM_CPUS_PER_TASK" --mpi)
else
  ARGS=(evolve "$CONFIG" --out "$RUN_DIR" --threads "$SLURM_CPUS_PER_TASK" --mpi)
fi
# one worker per node, plus rank 0 on the first node (it mostly sleeps: its waits do not spin)
srun --overcommit --ntasks=$((SLURM_NNODES + 1)) --distribution=block \
  --cpus-per-task="$SLURM_CPUS_PER_TASK" "$BIN" "${ARGS[@]}"
