// swarmsense command-line entry point.
//
// Exit codes: 0 done; 2 bad input (InputError: one line naming the file, line or flag);
// 130 / 143 interrupted by SIGINT / SIGTERM (one line saying how to resume); 1 anything else
// (one line, and where the details are: the run's or campaign's log.txt, else a log file
// written for the occasion). No internal exception text reaches the terminal.
#include <unistd.h>

#include <cstdlib>
#include <ctime>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>

#include "src/cli/commands.h"
#include "src/cli/render_commands.h"
#include "src/core/input_error.h"
#include "src/core/interrupt.h"
#include "src/core/logged_error.h"
#include "src/physics/mujoco_runtime.h"

namespace swarmsense {
namespace {

int RunCommand(int argc, char** argv) {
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
  if (args.command == "view") return CommandView(args);
  if (args.command == "help" || args.command == "--help" || args.command.empty())
    return CommandHelp();
  throw InputError("unknown command '" + args.command +
                   "'; allowed: evolve, evaluate, replay, transfer, scene, render, snapshot, "
                   "bench, bench-render, campaign, report, view, help");
}

// Writes an unexpected failure's details to $TMPDIR/swarmsense-error-PID.log; its path, or ""
// if it cannot be written.
std::string WriteErrorLog(int argc, char** argv, const std::string& details) {
  const char* tmp = std::getenv("TMPDIR");
  const std::string path = std::string(tmp && *tmp ? tmp : "/tmp") + "/swarmsense-error-" +
                           std::to_string(::getpid()) + ".log";
  std::ofstream out(path);
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof(stamp), "%Y-%m-%d %H:%M:%S", std::localtime(&now));
  out << stamp << "  command:";
  for (int i = 0; i < argc; ++i) out << " " << argv[i];
  out << "\n" << stamp << "  " << details << "\n";
  return out ? path : "";
}

// One line for an exception no command caught: its text if meant for a user, else a summary
// and where the details went.
int ReportUnexpected(int argc, char** argv, const std::string& summary, bool shown,
                     const std::string& details) {
  if (shown) {
    std::cerr << "swarmsense: error: " << summary << "\n";
    return 1;
  }
  const std::string log = WriteErrorLog(argc, argv, details);
  std::cerr << "swarmsense: error: " << summary
            << (log.empty() ? "" : " (details in " + log + ")") << "\n";
  return 1;
}

}  // namespace
}  // namespace swarmsense

int main(int argc, char** argv) {
  using namespace swarmsense;
  InstallMujocoHandlers();
  try {
    return RunCommand(argc, argv);
  } catch (const InputError& e) {
    std::cerr << "swarmsense: " << e.what() << "\n";
    return 2;
  } catch (const Interrupted& e) {
    std::cerr << "swarmsense: " << e.what() << "\n";
    return e.ExitCode();
  } catch (const LoggedError& e) {
    std::cerr << "swarmsense: error: " << e.what()
              << (e.advice().empty() ? "" : "; " + e.advice()) << " (details in "
              << e.log_path() << ")\n";
    return 1;
  } catch (const std::exception& e) {
    return ReportUnexpected(argc, argv, UserFacingText(e), HasUserFacingText(e), LogText(e));
  } catch (...) {
    return ReportUnexpected(argc, argv, "internal error", false, "an exception of unknown type");
  }
}
