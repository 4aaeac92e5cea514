#include "src/cli/evolve_mpi_command.h"

#include <cstdlib>
#include <string>

#include "src/core/input_error.h"

namespace swarmsense {

void RefuseMpiJobWithoutMpiFlag() {
  // Open MPI's mpirun tells every process the job's size
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (size && std::atoi(size) > 1)
    throw InputError("evolve runs under mpirun with " + std::string(size) +
                     " ranks but without --mpi: every rank would run its own evolution; add "
                     "--mpi (mpirun -np N swarmsense evolve ... --mpi)");
}

}  // namespace swarmsense

#ifdef SWARMSENSE_HAVE_MPI

#include <exception>
#include <iostream>
#include <optional>
#include <string>

#include "src/cli/evolve_target.h"
#include "src/mpi/mpi_session.h"
#include "src/mpi/mpi_trial_runner.h"
#include "src/mpi/mpi_trial_worker.h"

namespace swarmsense {

namespace {

// Loads the target on every rank (a collective). Returns it when every rank loaded the same
// one. Else rank 0 throws its error, or one naming the ranks that failed (main prints it,
// once), the other ranks return nullopt, and a worker whose own load failed while rank 0's
// worked prints its error with its rank.
std::optional<EvolveTarget> LoadOnEveryRank(const CliArgs& args, const MpiSession& mpi) {
  std::optional<EvolveTarget> target;
  std::exception_ptr failure;
  std::string error;
  try {
    target = LoadEvolveTarget(args);
  } catch (const std::exception& e) {
    failure = std::current_exception();
    error = e.what();
  }
  // everyone must have loaded it
  const std::vector<int> loaded = mpi.AllStatuses(!failure);
  std::string failed_ranks;
  for (int rank = 1; rank < mpi.size(); ++rank) {
    if (loaded[rank]) continue;
    if (!failed_ranks.empty()) failed_ranks += ", ";
    failed_ranks += std::to_string(rank);
  }
  if (failure && mpi.rank() == 0) std::rethrow_exception(failure);
  if (!loaded[0]) return std::nullopt;
  if (failure) std::cerr << "swarmsense: rank " << mpi.rank() << ": " << error << "\n";
  if (!failed_ranks.empty()) {
    if (mpi.rank() == 0)
      throw InputError("--mpi: rank(s) " + failed_ranks + " could not load what rank 0 loaded " +
                       "(their messages above): every rank must see the same files");
    return std::nullopt;
  }
  // ... and loaded the same experiment into the same folder
  const std::string identity = EmitYaml(target->experiment.effective) + "\nrun " +
                               target->paths.dir + (target->resume ? " (resume)" : "");
  if (!mpi.SameAsRankZero(identity)) {
    if (mpi.rank() == 0)
      throw InputError(
          "--mpi: the ranks loaded different experiments: every rank must read the "
          "same config (same path and contents on every node)");
    return std::nullopt;
  }
  return target;
}

// Rank 0: the evolution with its trials on the workers, which are released at the end with
// this rank's exit code (2 for bad input found while starting, e.g. a non-empty --out).
int EvolveOnRankZero(const EvolveTarget& target, const MpiSession& mpi) {
  MpiTrialRunner runner(mpi.size());
  EvolveOptions options;
  options.progress = &std::cout;
  options.runner = &runner;
  std::cout << runner.Describe() << "\n";
  int code = 1;
  try {
    code = RunEvolveTarget(target, options);
  } catch (const InputError&) {
    runner.ReleaseWorkers(2);
    throw;
  } catch (...) {
    runner.ReleaseWorkers(1);
    throw;
  }
  runner.ReleaseWorkers(code);
  return code;
}

}  // namespace

int CommandEvolveMpi(const CliArgs& args) {
  MpiSession mpi;
  if (mpi.size() < 2)
    throw InputError(
        "--mpi needs at least 2 ranks (rank 0 runs the evolution, ranks 1..N-1 "
        "its trials), got 1: run `mpirun -np N swarmsense evolve ... --mpi` with "
        "N >= 2, or drop --mpi");
  const std::optional<EvolveTarget> target = LoadOnEveryRank(args, mpi);
  if (!target) return 2;
  if (mpi.rank() == 0) return EvolveOnRankZero(*target, mpi);
  // a worker: the trials on its own thread pool (threads from the config or --threads)
  ThreadPool pool(target->experiment.threads);
  return ServeTrials(*target->experiment.scenario, pool);
}

}  // namespace swarmsense

#else  // built without MPI

namespace swarmsense {

int CommandEvolveMpi(const CliArgs&) {
  throw InputError(
      "--mpi: this swarmsense was built without MPI (Open MPI was not found when "
      "it was configured): install libopenmpi-dev and openmpi-bin (scripts/setup.sh) "
      "and rebuild, or run evolve without --mpi");
}

}  // namespace swarmsense

#endif
