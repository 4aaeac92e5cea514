#include "src/run/slurm_jobs.h"

#include <filesystem>
#include <sstream>

#include "src/core/input_error.h"
#include "src/core/quoted_value.h"
#include "src/core/shell_quote.h"

namespace swarmsense {

namespace {

// "swarmsense-<stem of the campaign file>".
std::string JobName(const SlurmJobTarget& target) {
  std::string name = "swarmsense-";
  name += std::filesystem::path(target.campaign_file).stem().string();
  return name;
}

// The #SBATCH lines every job shares: name, CPUs, time, partition, account, output.
void PutCommonOptions(std::ostringstream& out, const std::string& name, const SlurmOptions& options,
                      const std::string& log) {
  out << "#SBATCH --job-name=" << name << "\n";
  out << "#SBATCH --cpus-per-task=" << options.cpus_per_task << "\n";
  if (!options.time.empty()) out << "#SBATCH --time=" << options.time << "\n";
  if (!options.partition.empty()) out << "#SBATCH --partition=" << options.partition << "\n";
  if (!options.account.empty()) out << "#SBATCH --account=" << options.account << "\n";
  out << "#SBATCH --output=" << log << "\n";
  out << "#SBATCH --open-mode=append\n";
}

// `BIN campaign FILE --out DIR`, each path one shell word whatever it holds.
std::string CampaignCommand(const SlurmJobTarget& target) {
  return ShellQuote(target.binary) + " campaign " + ShellQuote(target.campaign_file) + " --out " +
         ShellQuote(target.paths.dir);
}

}  // namespace

std::string SlurmArraySpec(const std::vector<int>& tasks) {
  std::string spec;
  for (size_t i = 0; i < tasks.size();) {
    // the longest run of consecutive indices from i
    size_t j = i;
    while (j + 1 < tasks.size() && tasks[j + 1] == tasks[j] + 1) ++j;
    if (!spec.empty()) spec += ",";
    spec += std::to_string(tasks[i]);
    if (j > i) {
      spec += '-';
      spec += std::to_string(tasks[j]);
    }
    i = j + 1;
  }
  return spec;
}

std::string SlurmRunsScript(const Campaign& campaign, const SlurmJobTarget& target,
                            const SlurmOptions& options, const std::vector<int>& tasks) {
  const SlurmJobPaths jobs(target.paths);
  const std::vector<CampaignRunId> runs = CampaignRuns(campaign);
  const bool mpi = options.ranks >= 2;
  std::ostringstream out;
  out << "#!/bin/bash\n"
      << "# Campaign " << target.campaign_file << " as a SLURM job array, written by `swarmsense\n"
      << "# campaign --slurm` (run that again to submit what is unfinished: it rewrites this\n"
      << "# file). Task K runs run RUNS[K] (SETUP:RUN) of the campaign: its evolution, resumed\n"
      << "# from its checkpoint if it has one, and its post-evaluation; the task of a finished\n"
      << "# run ends at once. Its output: " << jobs.logs() << "/task_K.out (appended).\n";
  if (mpi)
    out << "# Each run on " << options.ranks << " MPI ranks: rank 0 (it coordinates and mostly\n"
        << "# sleeps) beside the first of " << options.ranks - 1 << " workers of "
        << options.cpus_per_task << " threads.\n";
  PutCommonOptions(out, JobName(target), options, jobs.logs() + "/task_%a.out");
  out << "#SBATCH --array=" << SlurmArraySpec(tasks) << "\n";
  out << "#SBATCH --ntasks=" << (mpi ? options.ranks - 1 : 1) << "\n";
  out << "#SBATCH --requeue\n";
  out << "set -euo pipefail\n\n";
  // the table of every run, so that task K is run K whatever was submitted
  out << "RUNS=(";
  for (size_t k = 0; k < runs.size(); ++k)
    out << (k == 0       ? ""
            : k % 8 == 0 ? "\n      "
                         : " ")
        << ShellQuote(CampaignRunName(campaign, runs[k]));
  out << ")\n";
  out << "RUN=${RUNS[$SLURM_ARRAY_TASK_ID]}\n";
  out << "echo \"swarmsense: task $SLURM_ARRAY_TASK_ID (job ${SLURM_ARRAY_JOB_ID}_"
         "$SLURM_ARRAY_TASK_ID) on $(hostname): run $RUN, $(date '+%F %T')\"\n";
  if (mpi)
    out << "exec srun --mpi=pmix --overcommit --ntasks=" << options.ranks
        << " --cpus-per-task=\"$SLURM_CPUS_PER_TASK\" \\\n  " << CampaignCommand(target)
        << " --only-run \"$RUN\" --threads \"$SLURM_CPUS_PER_TASK\" --mpi\n";
  else
    out << "exec " << CampaignCommand(target)
        << " --only-run \"$RUN\" --threads \"$SLURM_CPUS_PER_TASK\"\n";
  return out.str();
}

std::string SlurmFinalScript(const Campaign& campaign, const SlurmJobTarget& target,
                             const SlurmOptions& options) {
  const SlurmJobPaths jobs(target.paths);
  std::ostringstream out;
  out << "#!/bin/bash\n"
      << "# The final step of campaign " << target.campaign_file << ", after its job array\n"
      << "# (written by `swarmsense campaign --slurm`, submitted with --dependency=afterok):\n"
      << "# each of its " << campaign.setups.size()
      << " setups' best run traced, rendered and recorded, runs.csv and\n"
      << "# setups.csv, then the report (" << target.paths.dir << "/report/index.html).\n";
  PutCommonOptions(out, JobName(target) + "-final", options, jobs.logs() + "/final.out");
  out << "#SBATCH --ntasks=1\n";
  out << "set -euo pipefail\n\n";
  out << "echo \"swarmsense: final job $SLURM_JOB_ID on $(hostname), $(date '+%F %T')\"\n";
  out << CampaignCommand(target) << " --finish --threads \"$SLURM_CPUS_PER_TASK\"\n";
  out << ShellQuote(target.binary) << " report " << ShellQuote(target.paths.dir) << "\n";
  return out.str();
}

void RequireScriptSafePath(const std::string& path, const std::string& what) {
  for (char c : path)
    if (static_cast<unsigned char>(c) <= ' ' || c == 0x7F || c == '\'' || c == '"' || c == '%' ||
        c == '\\' || c == '$' || c == '`')
      throw InputError(what + " " + QuotedValue(path) +
                       ": --slurm writes it into job scripts, so it may not hold spaces, quotes, "
                       "'%', '\\', '$', '`' or control characters; choose another");
}

}  // namespace swarmsense
