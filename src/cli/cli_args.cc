#include "src/cli/cli_args.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>

#include "src/core/did_you_mean.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/core/quoted_value.h"

namespace swarmsense {

namespace {

// What an output flag of a command names: a folder the command creates, or a file it writes.
enum class OutputKind { kFolder, kFile };
struct OutputFlag {
  const char* command;
  const char* flag;
  OutputKind kind;
};
const OutputFlag kOutputFlags[] = {
    {"evolve", "out", OutputKind::kFolder},  {"campaign", "out", OutputKind::kFolder},
    {"report", "out", OutputKind::kFolder},  {"snapshot", "out", OutputKind::kFolder},
    {"evaluate", "out", OutputKind::kFile},  {"replay", "trace", OutputKind::kFile},
    {"replay", "record", OutputKind::kFile}, {"scene", "out", OutputKind::kFile},
    {"render", "out", OutputKind::kFile},    {"transfer-card", "out", OutputKind::kFolder}};

// Commands whose --out may be given as -o too; render, snapshot, view and robustness read -o
// themselves (src/cli/render_commands.h's TakeOutput), with what it names in their messages.
const char* const kDashOCommands[] = {"evolve",   "campaign", "report",
                                      "evaluate", "scene",    "transfer-card"};

// For those commands: a positional "-o PATH" becomes the flag --out PATH.
void DashOAsOut(CliArgs& args) {
  if (std::find(std::begin(kDashOCommands), std::end(kDashOCommands), args.command) ==
      std::end(kDashOCommands))
    return;
  auto& words = args.positional;
  const auto dash_o = std::find(words.begin(), words.end(), "-o");
  if (dash_o == words.end()) return;
  if (dash_o + 1 == words.end()) throw InputError("-o needs a value (the output path)");
  if (args.Has("out")) throw InputError("give -o or --out, not both");
  args.flags["out"] = *(dash_o + 1);
  words.erase(dash_o, dash_o + 2);
  if (std::find(words.begin(), words.end(), "-o") != words.end())
    throw InputError("-o is given twice; give it once");
}

// "1st", "2nd", "3rd", "4th", ...
std::string Ordinal(size_t n) {
  const char* suffix = n % 100 / 10 == 1 ? "th"
                       : n % 10 == 1     ? "st"
                       : n % 10 == 2     ? "nd"
                       : n % 10 == 3     ? "rd"
                                         : "th";
  return std::to_string(n) + suffix;
}

// Throws InputError for an output flag whose path cannot be what the command makes of it.
void CheckOutputPaths(const CliArgs& args) {
  for (const OutputFlag& output : kOutputFlags) {
    if (args.command != output.command || !args.Has(output.flag) || args.LacksValue(output.flag))
      continue;
    const std::string path = args.Get(output.flag, "");
    if (output.kind == OutputKind::kFolder)
      RequireFolderPath(path, std::string("--") + output.flag);
    else
      RequireOutputFilePath(path, std::string("--") + output.flag);
  }
}

}  // namespace

CliArgs ParseCli(int argc, const char* const* argv) {
  CliArgs args;
  if (argc > 1) args.command = argv[1];
  for (int i = 2; i < argc; ++i) {
    const std::string word = argv[i];
    // positionals (single-dash words such as -o among them): never empty
    if (word.rfind("--", 0) != 0) {
      if (word.empty() && !args.positional.empty() && args.positional.back() == "-o")
        throw InputError("-o is empty (\"\"); give a path");
      if (word.empty())
        throw InputError("the " + Ordinal(args.positional.size() + 1) + " argument of '" +
                         args.command + "' is empty (\"\"); give a path or value");
      args.positional.push_back(word);
      continue;
    }
    // each flag once, as --flag value or --flag=value; switches take no value
    const size_t equals = word.find('=');
    const std::string flag =
        word.substr(2, equals == std::string::npos ? std::string::npos : equals - 2);
    if (args.Has(flag)) throw InputError(CappedText("--" + flag) + " is given twice; give it once");
    const bool is_switch = flag == "mpi" || flag == "help" || flag == "slurm" ||
                           flag == "dry-run" || flag == "finish" || flag == "json";
    if (is_switch && equals != std::string::npos)
      throw InputError("--" + flag + " takes no value, got " + QuotedValue(word));
    if (is_switch) {
      args.flags[flag] = "on";
      continue;
    }
    if (equals != std::string::npos) {
      if (equals + 1 == word.size())
        throw InputError(CappedText(word) + " is empty; give a path or value after '='");
      args.flags[flag] = word.substr(equals + 1);
      continue;
    }
    // the value: present and not the next flag (else Check reports it, once the flag is known)
    if (i + 1 >= argc || std::string(argv[i + 1]).rfind("--", 0) == 0) {
      args.flags[flag] = "";
      args.missing_values.push_back(
          {flag, i + 1 >= argc ? "" : ", got the flag " + CappedText(argv[i + 1])});
      continue;
    }
    const std::string value = argv[++i];
    if (value.empty())
      throw InputError(CappedText(word) + " is empty (\"\"); give a path or value");
    args.flags[flag] = value;
  }
  // -h anywhere asks for the verb's help
  const auto h = std::find(args.positional.begin(), args.positional.end(), "-h");
  if (h != args.positional.end()) {
    args.positional.erase(h);
    args.flags["help"] = "on";
  }
  DashOAsOut(args);
  CheckOutputPaths(args);
  return args;
}

void CliArgs::Check(const std::vector<std::string>& allowed, size_t min_positional,
                    size_t max_positional) const {
  // unknown flags first (a typo is the likelier mistake), then flags without a value
  for (const auto& [flag, value] : flags) {
    if (std::find(allowed.begin(), allowed.end(), flag) != allowed.end()) continue;
    std::string list;
    for (const std::string& a : allowed) list += (list.empty() ? "--" : ", --") + a;
    throw InputError("unknown flag --" + CappedText(flag) + " for '" + command + "'" +
                     DidYouMean(flag, allowed, "--") +
                     "; allowed: " + (list.empty() ? "(none)" : list));
  }
  for (const auto& [flag, got] : missing_values)
    throw InputError("flag --" + CappedText(flag) + " needs a value" + got);
  // -o left among the positionals: this command writes no output it names
  if (std::find(positional.begin(), positional.end(), "-o") != positional.end())
    throw InputError("'" + command + "' takes no -o (it has no output path); see `swarmsense " +
                     command + " --help`");
  if (positional.size() < min_positional || positional.size() > max_positional)
    throw InputError(
        "'" + command + "' takes " + std::to_string(min_positional) +
        (max_positional == min_positional ? "" : " to " + std::to_string(max_positional)) +
        " argument(s), got " + std::to_string(positional.size()) + " (see `swarmsense help`)");
}

bool CliArgs::LacksValue(const std::string& flag) const {
  for (const auto& [name, got] : missing_values)
    if (name == flag) return true;
  return false;
}

std::string FlagOrigin(const CliArgs& args, const std::string& flag) {
  return "--" + flag + " " + CappedText(args.Get(flag, ""));
}

std::string CliArgs::Get(const std::string& flag, const std::string& def) const {
  const auto it = flags.find(flag);
  return it == flags.end() ? def : it->second;
}

long CliArgs::Integer(const std::string& flag, long def, long lo, long hi) const {
  if (!Has(flag)) return def;
  // the whole text, decimal, within long (from_chars reports overflow instead of wrapping)
  const std::string text = Get(flag, "");
  long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || value < lo ||
      value > hi)
    throw InputError("--" + flag + " must be an integer in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "], got " + QuotedValue(text));
  return value;
}

double CliArgs::Number(const std::string& flag, double def, double lo, double hi) const {
  if (!Has(flag)) return def;
  // the whole text a number (stod alone accepts "3x"), within the range (NaN is not)
  const std::string text = Get(flag, "");
  size_t used = 0;
  double value = NAN;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || std::isspace(static_cast<unsigned char>(text[0])) ||
      !(value >= lo && value <= hi))
    throw InputError("--" + flag + " must be a number in [" + ExactDouble(lo) + ", " +
                     ExactDouble(hi) + "], got " + QuotedValue(text));
  return value;
}

uint64_t CliArgs::Unsigned(const std::string& flag, uint64_t def) const {
  if (!Has(flag)) return def;
  // digits only: no sign (strtoull would wrap " -1" to 2^64 - 1), no space, no overflow
  const std::string text = Get(flag, "");
  uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || text[0] == '-' || error != std::errc() || end != text.data() + text.size())
    throw InputError("--" + flag + " must be an integer in [0, 18446744073709551615], got " +
                     QuotedValue(text));
  return value;
}

}  // namespace swarmsense
