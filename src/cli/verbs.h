// The swarmsense verbs: name, usage text and the function that runs each, in one table that
// the dispatcher, `help`, `VERB --help` and "did you mean" all read.
#pragma once

#include <string>
#include <vector>

#include "src/cli/cli_args.h"

namespace swarmsense {

struct Verb {
  const char* name;
  std::string usage;  // synopsis and explanation, as `help` prints them (indented lines)
  int (*run)(const CliArgs& args);
};

// Every verb, in the order `help` lists them.
const std::vector<Verb>& Verbs();

// The verb called `name`, or nullptr.
const Verb* FindVerb(const std::string& name);

// The names of every verb, in table order.
std::vector<std::string> VerbNames();

// `help`: every verb's usage. `help VERB` / `VERB --help`: that verb's usage only.
std::string HelpText();
std::string VerbHelpText(const Verb& verb);

// "swarmsense 0.1.0 (git 0123abcd4567, MuJoCo 2.2.2)".
std::string VersionText();

}  // namespace swarmsense
