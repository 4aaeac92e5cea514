// A campaign as SLURM jobs (src/run/slurm_options.h, src/run/slurm_jobs.h): the slurm: section
// and its checks, the array list, the job scripts' lines, and the SETUP:RUN names of runs.
#include "src/run/slurm_jobs.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "src/config/config_node.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/run/campaign_config.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using testing::TempDir;

// A campaign of setups `a` and `b`, 2 runs each, with `extra` appended to its file.
Campaign TwoByTwo(const TempDir& tmp, const std::string& extra = "") {
  const std::string path = tmp.path("c.yaml");
  WriteFileAtomically(path,
                      "runs: 2\nsetups:\n  a: {config: x.yaml}\n  b: {config: y.yaml}\n" + extra);
  return LoadCampaign(path);
}

std::string LoadError(const TempDir& tmp, const std::string& extra) {
  try {
    TwoByTwo(tmp, extra);
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(SlurmJobs, ArraySpecJoinsConsecutiveTasks) {
  EXPECT_EQ(SlurmArraySpec({0, 1, 2, 5, 7, 8}), "0-2,5,7-8");
  EXPECT_EQ(SlurmArraySpec({3}), "3");
  EXPECT_EQ(SlurmArraySpec({0, 2, 4}), "0,2,4");
  EXPECT_EQ(SlurmArraySpec({9, 10}), "9-10");
}

TEST(SlurmJobs, TimeLimitsInSlurmsFormatsOnly) {
  // sbatch --time: M, M:S, H:M:S, D-H, D-H:M, D-H:M:S, UNLIMITED
  for (const char* good :
       {"90", "5:30", "24:00:00", "1-00:00:00", "2-12", "3-4:30", "UNLIMITED", "0:30"})
    EXPECT_EQ(SlurmTextProblem("time", good), "") << good;
  for (const char* bad : {"24h", "0", "0:00", "1:60", "1-24", "1-2:3:4:5", "1:2:3:4", "-5", "",
                          "1:", ":5", "10 ", "1d"})
    EXPECT_NE(SlurmTextProblem("time", bad), "") << bad;
  EXPECT_EQ(SlurmTextProblem("time", "24h"),
            "must be a SLURM time limit (MINUTES, MINUTES:SECONDS, HOURS:MINUTES:SECONDS, "
            "DAYS-HOURS, DAYS-HOURS:MINUTES, DAYS-HOURS:MINUTES:SECONDS or UNLIMITED, e.g. "
            "'1-00:00:00' or '90'), got '24h'");
}

TEST(SlurmJobs, PartitionAndAccountNamesOnly) {
  for (const char* good : {"batch", "gpu,cpu", "a.b-c_d"})
    EXPECT_EQ(SlurmTextProblem("partition", good), "") << good;
  for (const char* bad : {"a b", "x;rm", "", ",a", "a,", "$(id)", "a\nb"})
    EXPECT_NE(SlurmTextProblem("partition", bad), "") << bad;
  EXPECT_EQ(SlurmTextProblem("account", "proj42"), "");
  EXPECT_NE(SlurmTextProblem("account", "a,b"), "");  // one account
}

TEST(SlurmJobs, SectionIsOptionalAndNotPartOfTheEffectiveCampaign) {
  TempDir tmp;
  const Campaign plain = TwoByTwo(tmp);
  EXPECT_EQ(plain.slurm.cpus_per_task, 1);
  EXPECT_EQ(plain.slurm.ranks, 1);
  EXPECT_EQ(plain.slurm.partition, "");
  EXPECT_EQ(plain.slurm.time, "");
  const Campaign with = TwoByTwo(tmp,
                                 "slurm: {partition: batch, account: p1, time: \"1-00:00:00\", "
                                 "cpus_per_task: 16, ranks: 3}\n");
  EXPECT_EQ(with.slurm.partition, "batch");
  EXPECT_EQ(with.slurm.account, "p1");
  EXPECT_EQ(with.slurm.time, "1-00:00:00");
  EXPECT_EQ(with.slurm.cpus_per_task, 16);
  EXPECT_EQ(with.slurm.ranks, 3);
  // where runs go is not what they are: the same campaign.yaml either way
  EXPECT_EQ(EmitYaml(with.effective), EmitYaml(plain.effective));
  EXPECT_EQ(EmitYaml(plain.effective).find("slurm"), std::string::npos);
}

TEST(SlurmJobs, BadSectionValuesNameFileLineAndKey) {
  TempDir tmp;
  const std::string file = tmp.path("c.yaml");
  EXPECT_EQ(LoadError(tmp, "slurm:\n  cpus_per_task: 0\n"),
            file + ":6: slurm.cpus_per_task: must be an integer in [1, 4096], got 0");
  EXPECT_EQ(LoadError(tmp, "slurm:\n  ranks: many\n"),
            file + ":6: slurm.ranks: must be an integer in [1, 4096], got 'many'");
  EXPECT_EQ(LoadError(tmp, "slurm:\n  partition: a b\n"),
            file +
                ":6: slurm.partition: must be a partition name (letters, digits, '_', '.', "
                "'-'; ',' between several), got 'a b'");
  EXPECT_EQ(LoadError(tmp, "slurm:\n  tme: 10\n"),
            file +
                ":6: unknown key 'slurm.tme' (did you mean 'time'?); allowed here: account, "
                "cpus_per_task, partition, ranks, time");
}

TEST(SlurmJobs, RunsInCampaignOrderWithTheirNames) {
  // run 1 of every setup, then run 2: a:1 b:1 a:2 b:2
  TempDir tmp;
  const Campaign c = TwoByTwo(tmp);
  const std::vector<CampaignRunId> runs = CampaignRuns(c);
  ASSERT_EQ(runs.size(), 4u);
  std::vector<std::string> names;
  for (const CampaignRunId& id : runs) names.push_back(CampaignRunName(c, id));
  EXPECT_EQ(names, (std::vector<std::string>{"a:1", "b:1", "a:2", "b:2"}));
  const CampaignRunId b2 = ParseCampaignRun(c, "b:2", "--only-run");
  EXPECT_EQ(b2.setup, 1u);
  EXPECT_EQ(b2.run, 2);
  const std::string rule = "--only-run must be SETUP:RUN (e.g. a:1) with RUN in [1, 2], got ";
  for (const char* bad : {"a", "a:0", "a:3", "a:", "a:-1", "a:1x"}) {
    try {
      ParseCampaignRun(c, bad, "--only-run");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), rule + "'" + bad + "'");
    }
  }
  try {
    ParseCampaignRun(c, "zz:1", "--only-run");
    ADD_FAILURE() << "zz:1 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--only-run: " + tmp.path("c.yaml") + " has no setup 'zz'; its setups: a, b");
  }
}

// The lines of `text`.
std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines(1);
  for (char ch : text) {
    if (ch == '\n')
      lines.emplace_back();
    else
      lines.back() += ch;
  }
  return lines;
}

bool HasLine(const std::string& text, const std::string& line) {
  for (const std::string& l : Lines(text))
    if (l == line) return true;
  return false;
}

TEST(SlurmJobs, RunsScriptHoldsEveryRunAndOnlyTheGivenTasks) {
  TempDir tmp;
  const Campaign c = TwoByTwo(tmp);
  SlurmJobTarget target;
  target.binary = "/opt/ss/swarmsense";
  target.campaign_file = "/data/c.yaml";
  target.paths = CampaignPaths("/data/out");
  SlurmOptions options;  // the defaults: no partition, account or time lines
  const std::string one = SlurmRunsScript(c, target, options, {1, 3});
  EXPECT_EQ(one.rfind("#!/bin/bash\n", 0), 0u);
  EXPECT_TRUE(HasLine(one, "#SBATCH --job-name=swarmsense-c"));
  EXPECT_TRUE(HasLine(one, "#SBATCH --array=1,3"));
  EXPECT_TRUE(HasLine(one, "#SBATCH --ntasks=1"));
  EXPECT_TRUE(HasLine(one, "#SBATCH --cpus-per-task=1"));
  EXPECT_TRUE(HasLine(one, "#SBATCH --output=/data/out/slurm/logs/task_%a.out"));
  EXPECT_TRUE(HasLine(one, "#SBATCH --open-mode=append"));
  EXPECT_EQ(one.find("--partition"), std::string::npos);
  EXPECT_EQ(one.find("--account"), std::string::npos);
  EXPECT_EQ(one.find("--time"), std::string::npos);
  EXPECT_TRUE(HasLine(one, "RUNS=(a:1 b:1 a:2 b:2)"));
  EXPECT_TRUE(HasLine(one,
                      "exec /opt/ss/swarmsense campaign /data/c.yaml --out /data/out "
                      "--only-run \"$RUN\" --threads \"$SLURM_CPUS_PER_TASK\""));
  // 3 ranks of 8 threads: 2 tasks allocated (the workers), 3 started, rank 0 beside rank 1
  options.ranks = 3;
  options.cpus_per_task = 8;
  options.partition = "batch";
  options.account = "p1";
  options.time = "2-00:00:00";
  const std::string mpi = SlurmRunsScript(c, target, options, {0, 1, 2, 3});
  EXPECT_TRUE(HasLine(mpi, "#SBATCH --array=0-3"));
  EXPECT_TRUE(HasLine(mpi, "#SBATCH --ntasks=2"));
  EXPECT_TRUE(HasLine(mpi, "#SBATCH --cpus-per-task=8"));
  EXPECT_TRUE(HasLine(mpi, "#SBATCH --partition=batch"));
  EXPECT_TRUE(HasLine(mpi, "#SBATCH --account=p1"));
  EXPECT_TRUE(HasLine(mpi, "#SBATCH --time=2-00:00:00"));
  EXPECT_TRUE(HasLine(mpi,
                      "exec srun --mpi=pmix --overcommit --ntasks=3 "
                      "--cpus-per-task=\"$SLURM_CPUS_PER_TASK\" \\"));
  EXPECT_TRUE(HasLine(mpi,
                      "  /opt/ss/swarmsense campaign /data/c.yaml --out /data/out "
                      "--only-run \"$RUN\" --threads \"$SLURM_CPUS_PER_TASK\" --mpi"));
  // the final job: finish, then report
  const std::string final_job = SlurmFinalScript(c, target, options);
  EXPECT_TRUE(HasLine(final_job, "#SBATCH --job-name=swarmsense-c-final"));
  EXPECT_TRUE(HasLine(final_job, "#SBATCH --ntasks=1"));
  EXPECT_TRUE(HasLine(final_job, "#SBATCH --output=/data/out/slurm/logs/final.out"));
  EXPECT_TRUE(HasLine(final_job,
                      "/opt/ss/swarmsense campaign /data/c.yaml --out /data/out "
                      "--finish --threads \"$SLURM_CPUS_PER_TASK\""));
  EXPECT_TRUE(HasLine(final_job, "/opt/ss/swarmsense report /data/out"));
}

TEST(SlurmJobs, MetacharactersInPathsAreQuotedInEveryCommand) {
  // `; & | < > ( ) * ? { }` pass RequireScriptSafePath (#SBATCH lines take them) but would end
  // or redirect a command: every path of a command line is one single-quoted word
  TempDir tmp;
  const Campaign c = TwoByTwo(tmp);
  SlurmJobTarget target;
  target.binary = "/opt/b(1)/swarmsense";
  target.campaign_file = "/data/c;id.yaml";
  target.paths = CampaignPaths("/scratch/a;id&|<>()*?{}");
  for (const std::string& path : {target.binary, target.campaign_file, target.paths.dir})
    EXPECT_NO_THROW(RequireScriptSafePath(path, "--out")) << path;
  SlurmOptions options;
  const std::string one = SlurmRunsScript(c, target, options, {0});
  EXPECT_TRUE(HasLine(one,
                      "exec '/opt/b(1)/swarmsense' campaign '/data/c;id.yaml' --out "
                      "'/scratch/a;id&|<>()*?{}' --only-run \"$RUN\" --threads "
                      "\"$SLURM_CPUS_PER_TASK\""));
  options.ranks = 2;
  EXPECT_TRUE(HasLine(SlurmRunsScript(c, target, options, {0}),
                      "  '/opt/b(1)/swarmsense' campaign '/data/c;id.yaml' --out "
                      "'/scratch/a;id&|<>()*?{}' --only-run \"$RUN\" --threads "
                      "\"$SLURM_CPUS_PER_TASK\" --mpi"));
  const std::string final_job = SlurmFinalScript(c, target, options);
  EXPECT_TRUE(HasLine(final_job,
                      "'/opt/b(1)/swarmsense' campaign '/data/c;id.yaml' --out "
                      "'/scratch/a;id&|<>()*?{}' --finish --threads \"$SLURM_CPUS_PER_TASK\""));
  EXPECT_TRUE(HasLine(final_job, "'/opt/b(1)/swarmsense' report '/scratch/a;id&|<>()*?{}'"));
}

TEST(SlurmJobs, PathsThatCannotStandInAScriptAreRefused) {
  EXPECT_NO_THROW(RequireScriptSafePath("/data/runs/exp_a-1.2/x", "--out"));
  for (const char* bad :
       {"/data/my runs", "/data/it's", "/data/100%", "/data/$HOME", "/a\\b", "/a`id`", "/a\"b"})
    EXPECT_THROW(RequireScriptSafePath(bad, "--out"), InputError) << bad;
}

}  // namespace
}  // namespace swarmsense
