#include "src/cli/mpi_job.h"

#include <cstdlib>
#include <string>

#include "src/core/input_error.h"

namespace swarmsense {

MpiLiveness LivenessFromFlags(const CliArgs& args) {
  MpiLiveness liveness;
  liveness.timeout_s =
      static_cast<double>(args.Integer("mpi-timeout", kDefaultMpiTimeoutS, 1, 86400));
  return liveness;
}

void RefuseMpiJobWithoutMpiFlag(const CliArgs& args) {
  if (args.Has("mpi-timeout"))
    throw InputError(
        "--mpi-timeout goes with --mpi (how long a silent MPI worker is waited "
        "for); add --mpi or drop --mpi-timeout");
  // Open MPI's mpirun tells every process the job's size
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (size && std::atoi(size) > 1)
    throw InputError(args.command + " runs under mpirun with " + std::string(size) +
                     " ranks but without --mpi: every rank would do all the work on its own; "
                     "add --mpi (mpirun -np N swarmsense " +
                     args.command + " ... --mpi)");
}

}  // namespace swarmsense

#ifdef SWARMSENSE_HAVE_MPI

#include <exception>
#include <iostream>

#include "src/config/config_node.h"
#include "src/mpi/mpi_session.h"
#include "src/mpi/mpi_trial_runner.h"
#include "src/mpi/mpi_trial_worker.h"

namespace swarmsense {

namespace {

// Bad input, as main prints it. Rank 0 prints it itself, before MPI_Finalize and before its
// workers are released: a worker that ends first with exit code 2 makes mpirun end the job,
// and rank 0's message with it.
void PrintInputError(const InputError& error) {
  std::cerr << "swarmsense: " << error.what() << "\n";
  std::cerr.flush();
}

// Runs `job.load` on every rank (a collective). Returns its experiment when every rank loaded
// the same. Else rank 0 throws its error, or one naming the ranks that failed (main prints it,
// once), the other ranks return null, and a worker whose own load failed while rank 0's worked
// prints its error with its rank.
const Experiment* LoadOnEveryRank(const MpiJob& job, const CliArgs& args, const MpiSession& mpi,
                                  MpiLiveness* liveness) {
  const Experiment* experiment = nullptr;
  std::exception_ptr failure;
  std::string error;
  try {
    *liveness = LivenessFromFlags(args);
    experiment = &job.load();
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
  if (!loaded[0]) return nullptr;
  if (failure) std::cerr << "swarmsense: rank " << mpi.rank() << ": " << error << "\n";
  if (!failed_ranks.empty()) {
    if (mpi.rank() == 0)
      throw InputError("--mpi: rank(s) " + failed_ranks + " could not load what rank 0 loaded " +
                       "(their messages above): every rank must see the same files");
    return nullptr;
  }
  // ... and loaded the same thing
  if (!mpi.SameAsRankZero(job.identity())) {
    if (mpi.rank() == 0)
      throw InputError(
          "--mpi: the ranks loaded different experiments: every rank must read the "
          "same config (same path and contents on every node)");
    return nullptr;
  }
  return experiment;
}

// Rank 0: the work with its trials on the workers, which are released at the end with this
// rank's exit code (2 for bad input found while starting, e.g. a non-empty --out).
int RunOnRankZero(const MpiJob& job, const MpiSession& mpi, const MpiLiveness& liveness) {
  MpiTrialRunner runner(mpi.size(), liveness);
  std::cout << runner.Describe() << "\n";
  int code = 1;
  try {
    code = job.run(runner);
  } catch (const InputError& error) {
    PrintInputError(error);  // before the workers are released, and can end the job
    runner.ReleaseWorkers(2);
    return 2;
  } catch (...) {
    runner.ReleaseWorkers(1);
    throw;
  }
  runner.ReleaseWorkers(code);
  return code;
}

}  // namespace

int RunMpiJob(const MpiJob& job, const CliArgs& args) {
  MpiSession mpi;
  // bad input is printed here (PrintInputError), not by main
  try {
    if (mpi.size() < 2)
      throw InputError(
          "--mpi needs at least 2 ranks (rank 0 runs the evolution, ranks 1..N-1 "
          "its trials), got 1: run `mpirun -np N swarmsense ... --mpi` with "
          "N >= 2, or drop --mpi");
    MpiLiveness liveness;
    const Experiment* experiment = LoadOnEveryRank(job, args, mpi, &liveness);
    if (!experiment) return 2;
    if (mpi.rank() == 0) return RunOnRankZero(job, mpi, liveness);
    // a worker: the trials on its own thread pool (threads from the config or --threads)
    ThreadPool pool(experiment->threads);
    return ServeTrials(experiment->EvolutionScenario(), pool, liveness);
  } catch (const InputError& error) {
    PrintInputError(error);
    return 2;
  }
}

}  // namespace swarmsense

#else  // built without MPI

namespace swarmsense {

int RunMpiJob(const MpiJob&, const CliArgs&) {
  throw InputError(
      "--mpi: this swarmsense was built without MPI (Open MPI was not found when "
      "it was configured): install libopenmpi-dev and openmpi-bin (scripts/setup.sh) "
      "and rebuild, or run without --mpi");
}

}  // namespace swarmsense

#endif
