// A campaign as SLURM jobs (`campaign FILE --slurm`): the job scripts, written into the
// campaign folder so that a user can read (and submit) exactly what runs.
//
//   DIR/slurm/runs.sbatch    a job array: task K runs run K of CampaignRuns (a table in the
//                            script names each task's SETUP:RUN): `campaign FILE --out DIR
//                            --only-run SETUP:RUN`, its evolution (resumed from its checkpoint
//                            if it has one) and post-evaluation; with ranks >= 2 under
//                            `srun --mpi=pmix` with --mpi. The array holds only unfinished
//                            runs, and a finished run's task ends at once anyway.
//   DIR/slurm/final.sbatch   after the array (afterok): `campaign FILE --out DIR --finish`
//                            (traces, videos, records, runs.csv, setups.csv) and `report DIR`
//   DIR/slurm/logs/task_K.out, final.out   each task's and the final job's output, appended
//                            across submissions (SLURM's own lines, e.g. a time-out, included)
//   DIR/slurm/jobs.txt       the last submission's job ids ("array 12", "final 13"): a new
//                            submission is refused while squeue still lists one of them
//
// Paths in the scripts are absolute: the binary, the campaign file and the folder must be on a
// file system every node sees. In the scripts' commands every path and run name is one shell
// word (ShellQuote, src/core/shell_quote.h), so `; & | < > ( ) * ? { }` in it run nothing.
#pragma once

#include <string>
#include <vector>

#include "src/run/campaign.h"
#include "src/run/slurm_options.h"

namespace swarmsense {

// Where the scripts and logs go in a campaign folder.
struct SlurmJobPaths {
  explicit SlurmJobPaths(const CampaignPaths& campaign) : dir(campaign.dir + "/slurm") {}
  std::string dir;
  std::string runs_script() const { return dir + "/runs.sbatch"; }
  std::string final_script() const { return dir + "/final.sbatch"; }
  std::string logs() const { return dir + "/logs"; }
  std::string jobs() const { return dir + "/jobs.txt"; }
};

// What the scripts run: absolute paths of the binary, the campaign file and its folder.
struct SlurmJobTarget {
  std::string binary;
  std::string campaign_file;
  CampaignPaths paths{""};
};

// SLURM's --array list of task indices in increasing order, ranges joined: {0,1,2,5,7,8} ->
// "0-2,5,7-8".
std::string SlurmArraySpec(const std::vector<int>& tasks);

// The array job's script for `tasks` (indices into CampaignRuns(campaign), increasing, not
// empty).
std::string SlurmRunsScript(const Campaign& campaign, const SlurmJobTarget& target,
                            const SlurmOptions& options, const std::vector<int>& tasks);

// The final job's script.
std::string SlurmFinalScript(const Campaign& campaign, const SlurmJobTarget& target,
                             const SlurmOptions& options);

// Throws InputError unless `path` can stand in an #SBATCH line (which sbatch reads without a
// shell: no quoting there) and in the scripts' comments: no spaces, quotes, '%' (sbatch's
// patterns), '\', '$', '`' or control characters. `what` names it ("--out").
void RequireScriptSafePath(const std::string& path, const std::string& what);

}  // namespace swarmsense
