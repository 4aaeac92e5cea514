// The swarmsense commands; each returns the process exit code and throws InputError on bad
// input (main prints it and exits with 2).
#pragma once

#include "src/cli/cli_args.h"

namespace swarmsense {

int CommandEvolve(const CliArgs& args);        // evolve CONFIG [flags] | evolve --resume RUN_DIR
int CommandEvaluate(const CliArgs& args);      // evaluate RUN_DIR [--samples N] [--genome FILE]
int CommandReplay(const CliArgs& args);        // replay RUN_DIR [--sample K] --trace FILE
int CommandBench(const CliArgs& args);         // bench [CONFIG] [--seconds S]
int CommandTransfer(const CliArgs& args);      // transfer RUN_DIR --to F[,F...]
int CommandTransferCard(const CliArgs& args);  // transfer-card RUN_DIR [--pseudo-realities K]
int CommandRobustness(const CliArgs& args);    // robustness RUN_DIR --sweep KEY=v1,v2,...
int CommandScene(const CliArgs& args);         // scene CONFIG [--out FILE]
int CommandCampaign(const CliArgs& args);      // campaign FILE.yaml [--threads N] [--out DIR]
int CommandReport(const CliArgs& args);        // report CAMPAIGN_DIR [--out DIR]
int CommandView(const CliArgs& args);          // view RUN_DIR [--sample K] -o FILE.html

}  // namespace swarmsense
