// swarmsense command-line entry point.
#include <iostream>

#include "src/cli/commands.h"
#include "src/cli/render_commands.h"
#include "src/core/input_error.h"
#include "src/physics/mujoco_runtime.h"

int main(int argc, char** argv) {
  using namespace swarmsense;
  InstallMujocoHandlers();
  try {
    const CliArgs args = ParseCli(argc, argv);
    if (args.command == "evolve") return CommandEvolve(args);
    if (args.command == "evaluate") return CommandEvaluate(args);
    if (args.command == "replay") return CommandReplay(args);
    if (args.command == "bench") return CommandBench(args);
    if (args.command == "scene") return CommandScene(args);
    if (args.command == "transfer") return CommandTransfer(args);
    if (args.command == "render") return CommandRender(args);
    if (args.command == "snapshot") return CommandSnapshot(args);
    if (args.command == "bench-render") return CommandBenchRender(args);
    if (args.command == "campaign") return CommandCampaign(args);
    if (args.command == "report") return CommandReport(args);
    if (args.command == "help" || args.command == "--help" || args.command.empty())
      return CommandHelp();
    throw InputError("unknown command '" + args.command +
                     "'; allowed: evolve, evaluate, replay, transfer, scene, render, snapshot, "
                     "bench, bench-render, campaign, report, help");
  } catch (const InputError& e) {
    std::cerr << "swarmsense: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "swarmsense: error: " << e.what() << "\n";
    return 1;
  }
}
