// Submitting job scripts with SLURM's sbatch (`campaign --slurm`).
#pragma once

#include <string>
#include <vector>

namespace swarmsense {

// The path of `sbatch` in PATH, or "" when there is none.
std::string FindSbatch();

// Runs `sbatch --parsable OPTIONS... SCRIPT` and returns the job id it prints. Throws
// InputError with sbatch's own first line of error when it refuses (a partition or account
// the cluster does not know, a time limit above the partition's, ...), naming `what`.
std::string SubmitBatchScript(const std::string& sbatch, const std::vector<std::string>& options,
                              const std::string& script, const std::string& what);

}  // namespace swarmsense
