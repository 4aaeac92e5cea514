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

  // Throws InputError for a flag not in `allowed`, or a wrong number of positionals.
  void Check(const std::vector<std::string>& allowed, size_t min_positional,
             size_t max_positional) const;
  bool Has(const std::string& flag) const { return flags.count(flag) > 0; }
  std::string Get(const std::string& flag, const std::string& def) const;
  // An integer flag in [lo, hi]; throws InputError naming the flag.
  long Integer(const std::string& flag, long def, long lo, long hi) const;
  // A non-negative 64-bit integer flag (seeds); throws InputError naming the flag.
  uint64_t Unsigned(const std::string& flag, uint64_t def) const;
};

// Splits argv; every flag takes one value except the switch --mpi (stored as "on"). Throws
// InputError for a flag without a value.
CliArgs ParseCli(int argc, const char* const* argv);

}  // namespace swarmsense
