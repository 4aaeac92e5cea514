// SLURM's client commands as `campaign --slurm` uses them: sbatch to submit job scripts,
// squeue to see which of a campaign's earlier jobs are still there.
#pragma once

#include <string>
#include <vector>

namespace swarmsense {

// The path of `name` (e.g. "sbatch") in PATH, or "" when there is none.
std::string FindProgram(const std::string& name);

// Runs `sbatch --parsable OPTIONS... SCRIPT` and returns the job id it prints. Throws
// InputError with sbatch's own first line of error when it refuses (a partition or account
// the cluster does not know, a time limit above the partition's, ...), naming `what`.
std::string SubmitBatchScript(const std::string& sbatch, const std::vector<std::string>& options,
                              const std::string& script, const std::string& what);

// Those of `jobs` (job ids, an array's as its own id) that `squeue` still lists, pending or
// running. Throws InputError when squeue fails (the controller cannot be reached).
std::vector<std::string> QueuedJobs(const std::string& squeue,
                                    const std::vector<std::string>& jobs);

}  // namespace swarmsense
