#include "src/cli/figure_script.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>

#include "src/core/files.h"

namespace swarmsense {

std::string FigurePython() {
  const char* given = std::getenv("SWARMSENSE_PYTHON");
  return given && *given ? given : "/usr/bin/python3";
}

bool DrawFigure(const std::string& script_name, const std::string& csv, const std::string& prefix) {
  // the interpreter and the script, or a line saying what is missing
  const std::string script = ResolveDataPath(script_name);
  const std::string python = FigurePython();
  if (!PathExists(script) || ::access(python.c_str(), X_OK) != 0) {
    std::cout << "no figure: " << python << " or " << script
              << " is missing (python3-matplotlib, scripts/setup.sh)\n";
    return false;
  }
  // python script CSV --out PREFIX in a child process
  std::cout.flush();
  const pid_t child = ::fork();
  if (child == 0) {
    const char* argv[] = {python.c_str(), script.c_str(), csv.c_str(),
                          "--out",        prefix.c_str(), nullptr};
    ::execv(python.c_str(), const_cast<char* const*>(argv));
    std::_Exit(127);
  }
  int status = 0;
  if (child < 0 || ::waitpid(child, &status, 0) < 0 || !WIFEXITED(status) ||
      WEXITSTATUS(status) != 0) {
    std::cout << "the figure was not drawn (" << python << " " << script << " failed); the CSV is "
              << csv << "\n";
    return false;
  }
  return true;
}

}  // namespace swarmsense
