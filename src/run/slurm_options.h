// How a campaign goes to a SLURM cluster (`campaign FILE --slurm`): the optional `slurm:`
// section of a campaign file, each key overridden by the flag of the same name
// (`--cpus-per-task` for cpus_per_task). Every key is optional and nothing is site-specific:
// what is not given is left to the cluster's defaults.
//
//   slurm:
//     partition: batch       # --partition: where the jobs go (letters, digits, _ . - and ','
//                            #   between several); default: the cluster's default partition
//     account: proj42        # --account: whom they are billed to; default: the user's default
//     time: "1-00:00:00"     # --time of each run's task: MINUTES, MINUTES:SECONDS, H:M:S,
//                            #   DAYS-H, DAYS-H:M, DAYS-H:M:S or UNLIMITED; default: the
//                            #   partition's; the final job gets the same
//     cpus_per_task: 16      # --cpus-per-task: threads of each rank (default 1)
//     ranks: 1               # --ranks: MPI ranks per run (default 1: one process per run);
//                            #   N >= 2 runs it as `evolve --mpi` does: rank 0 plus N - 1
//                            #   workers of cpus_per_task threads each
//
// The section changes where and how fast runs go, never their results, so it is not recorded
// in the campaign folder's campaign.yaml: it may change between submissions.
#pragma once

#include <string>

#include "src/config/config_node.h"

namespace swarmsense {

struct SlurmOptions {
  std::string partition;  // empty: the cluster's default
  std::string account;    // empty: the user's default
  std::string time;       // per task; empty: the partition's default
  int cpus_per_task = 1;  // threads per rank
  int ranks = 1;          // MPI ranks per run; 1: no MPI
};

inline constexpr int kMaxSlurmCpusPerTask = 4096;
inline constexpr int kMaxSlurmRanks = 4096;

// Why `value` cannot be the text option `key` ("partition", "account" or "time"), or "" when
// it can ("must be ..., got '...'").
std::string SlurmTextProblem(const std::string& key, const std::string& value);

// Reads a `slurm:` map (every key optional); InputError naming file, line and key otherwise.
SlurmOptions ReadSlurmSection(ConfigNode node);

}  // namespace swarmsense
