#include "src/cli/evolve_mpi_command.h"

#include <iostream>
#include <optional>

#include "src/cli/evolve_target.h"
#include "src/cli/mpi_job.h"
#include "src/config/config_node.h"

namespace swarmsense {

int CommandEvolveMpi(const CliArgs& args) {
  std::optional<EvolveTarget> target;
  MpiJob job;
  job.load = [&]() -> const Experiment& {
    target = LoadEvolveTarget(args);
    return target->experiment;
  };
  // the same experiment into the same folder
  job.identity = [&] {
    return EmitYaml(target->experiment.effective) + "\nrun " + target->paths.dir +
           (target->resume ? " (resume)" : "");
  };
  job.run = [&](TrialBatchRunner& runner) {
    EvolveOptions options;
    options.progress = &std::cout;
    options.runner = &runner;
    return RunEvolveTarget(*target, options);
  };
  return RunMpiJob(job, args);
}

}  // namespace swarmsense
