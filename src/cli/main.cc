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

#include "src/cli/verbs.h"
#include "src/core/did_you_mean.h"
#include "src/core/input_error.h"
#include "src/core/interrupt.h"
#include "src/core/logged_error.h"
#include "src/core/quoted_value.h"
#include "src/physics/mujoco_runtime.h"

namespace swarmsense {
namespace {

// "unknown command 'evolv' (did you mean 'evolve'?); allowed: evolve, ..., help (...)".
InputError UnknownVerb(const std::string& word) {
  std::string list;
  for (const std::string& name : VerbNames()) list += name + ", ";
  return InputError("unknown command '" + CappedText(word) + "'" + DidYouMean(word, VerbNames()) +
                    "; allowed: " + list + "help (`swarmsense help` lists what each does)");
}

// `help [VERB]`: every verb's usage, or one verb's.
int PrintHelp(const CliArgs& args) {
  if (args.positional.empty()) {
    std::cout << HelpText();
    return 0;
  }
  const Verb* verb = FindVerb(args.positional[0]);
  if (!verb) throw InputError("help: " + std::string(UnknownVerb(args.positional[0]).what()));
  std::cout << VerbHelpText(*verb);
  return 0;
}

int RunCommand(int argc, char** argv) {
  const CliArgs args = ParseCli(argc, argv);
  // help and version need no verb
  if (args.command.empty() || args.command == "help" || args.command == "--help" ||
      args.command == "-h")
    return PrintHelp(args);
  if (args.command == "--version") {
    std::cout << VersionText() << "\n";
    return 0;
  }
  // the verb, its help, or what the user probably meant
  const Verb* verb = FindVerb(args.command);
  if (!verb) throw UnknownVerb(args.command);
  if (args.Has("help")) {
    std::cout << VerbHelpText(*verb);
    return 0;
  }
  return verb->run(args);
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
  std::cerr << "swarmsense: error: " << summary << (log.empty() ? "" : " (details in " + log + ")")
            << "\n";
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
    std::cerr << "swarmsense: error: " << e.what() << (e.advice().empty() ? "" : "; " + e.advice())
              << " (details in " << e.log_path() << ")\n";
    return 1;
  } catch (const std::exception& e) {
    return ReportUnexpected(argc, argv, UserFacingText(e), HasUserFacingText(e), LogText(e));
  } catch (...) {
    return ReportUnexpected(argc, argv, "internal error", false, "an exception of unknown type");
  }
}
