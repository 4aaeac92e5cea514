// Running the swarmsense binary from a test: its exit code and what it printed, plus the small
// file helpers the command-line tests share.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "src/core/files.h"

namespace swarmsense::testing {

// A whole file's text (the test fails on a read error through the thrown InputError).
inline std::string ReadText(const std::string& path) { return ReadFileOrThrow(path, "test file"); }

// Writes `text` to `path`.
inline void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

// 1-based line of the first line of `text` that starts with `line_start` (-1 and a test
// failure if none does).
inline int LineOf(const std::string& text, const std::string& line_start) {
  std::istringstream in(text);
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (line.rfind(line_start, 0) == 0) return n;
  }
  ADD_FAILURE() << "no line starts with '" << line_start << "'";
  return -1;
}

// `word` quoted for the shell.
inline std::string ShellWord(const std::string& word) {
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct Outcome {
  int code = -1;
  std::string out, err;
};

// Runs `swarmsense ARGS...` in folder `cwd` (the current one when empty; at most 60 s: a hang
// fails the test), stdin empty, stdout and stderr captured in files beside `scratch`.
inline Outcome RunSwarmsense(const std::vector<std::string>& args, const std::string& scratch,
                             const std::string& cwd = "") {
  std::string command = (cwd.empty() ? "" : "cd " + ShellWord(cwd) + " && ") +
                        "timeout -s KILL 60 " + ShellWord(SWARMSENSE_BINARY);
  for (const std::string& a : args) command.append(" ").append(ShellWord(a));
  const std::string out = scratch + ".stdout", err = scratch + ".stderr";
  command.append(" >").append(ShellWord(out)).append(" 2>").append(ShellWord(err));
  command.append(" </dev/null");
  const int status = std::system(command.c_str());
  Outcome o;
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.out = ReadText(out);
  o.err = ReadText(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return o;
}

}  // namespace swarmsense::testing
