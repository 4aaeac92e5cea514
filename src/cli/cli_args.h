// Command-line parsing: `swarmsense COMMAND [POSITIONAL...] [--flag value ...]`.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace swarmsense {

struct CliArgs {
  std::string command;
  std::vector<std::string> positional;
  std::map<std::string, std::string> flags;  // "--samples 100" -> {"samples", "100"}
  // flags given without a value, in command-line order, with what stood in its place
  // (", got the flag --x" or ""); reported by Check after unknown flags
  std::vector<std::pair<std::string, std::string>> missing_values;

  // Throws InputError for a flag not in `allowed` (with the closest allowed one), a flag
  // without a value, a -o the command does not take, or a wrong number of positionals.
  void Check(const std::vector<std::string>& allowed, size_t min_positional,
             size_t max_positional) const;
  bool Has(const std::string& flag) const { return flags.count(flag) > 0; }
  bool LacksValue(const std::string& flag) const;
  std::string Get(const std::string& flag, const std::string& def) const;
  // An integer flag in [lo, hi], plain decimal digits (an optional '-'); throws InputError
  // naming the flag, also for a value that does not fit 64 bits.
  long Integer(const std::string& flag, long def, long lo, long hi) const;
  // A number flag in [lo, hi] (decimal or exponent notation, e.g. 0.2 or 1e-3); throws
  // InputError naming the flag and the range.
  double Number(const std::string& flag, double def, double lo, double hi) const;
  // A non-negative 64-bit integer flag (seeds), plain decimal digits; throws InputError
  // naming the flag.
  uint64_t Unsigned(const std::string& flag, uint64_t def) const;
};

// "--population 4": how a flag that sets a config key is named in messages.
std::string FlagOrigin(const CliArgs& args, const std::string& flag);

// Splits argv; every flag takes one value, as `--flag value` or `--flag=value`, except the
// switches --mpi, --help, --slurm, --dry-run, --finish and --json (stored as "on"; -h anywhere is
// --help). `-o PATH` is --out PATH for evolve, campaign, report, evaluate, scene and transfer-card
// (render, snapshot, view and robustness take their -o themselves). Throws InputError, before any
// command runs, for: a flag given twice, an empty argument or value (""), and an output path that
// cannot be one (a file or a dangling symbolic link where a folder must be, a folder where a file
// must be, a missing or read-only folder). A flag without a value (or with another flag as its
// value) is kept in missing_values for Check, so that an unknown flag is named as unknown.
CliArgs ParseCli(int argc, const char* const* argv);

}  // namespace swarmsense
