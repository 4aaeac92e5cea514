#include "src/cli/cli_args.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>

#include "src/core/input_error.h"

namespace swarmsense {

CliArgs ParseCli(int argc, const char* const* argv) {
  CliArgs args;
  if (argc > 1) args.command = argv[1];
  for (int i = 2; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.rfind("--", 0) != 0) {
      args.positional.push_back(word);
      continue;
    }
    // switches take no value
    if (word == "--mpi") {
      args.flags["mpi"] = "on";
      continue;
    }
    if (i + 1 >= argc) throw InputError("flag " + word + " needs a value");
    args.flags[word.substr(2)] = argv[++i];
  }
  return args;
}

void CliArgs::Check(const std::vector<std::string>& allowed, size_t min_positional,
                    size_t max_positional) const {
  for (const auto& [flag, value] : flags) {
    if (std::find(allowed.begin(), allowed.end(), flag) != allowed.end()) continue;
    std::string list;
    for (const std::string& a : allowed) list += (list.empty() ? "--" : ", --") + a;
    throw InputError("unknown flag --" + flag + " for '" + command + "'; allowed: " +
                     (list.empty() ? "(none)" : list));
  }
  if (positional.size() < min_positional || positional.size() > max_positional)
    throw InputError("'" + command + "' takes " + std::to_string(min_positional) +
                     (max_positional == min_positional ? "" : " to " + std::to_string(max_positional)) +
                     " argument(s), got " + std::to_string(positional.size()) +
                     " (see `swarmsense help`)");
}

std::string CliArgs::Get(const std::string& flag, const std::string& def) const {
  const auto it = flags.find(flag);
  return it == flags.end() ? def : it->second;
}

long CliArgs::Integer(const std::string& flag, long def, long lo, long hi) const {
  if (!Has(flag)) return def;
  const std::string text = Get(flag, "");
  size_t used = 0;
  long value = 0;
  try {
    value = std::stol(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || value < lo || value > hi)
    throw InputError("--" + flag + " must be an integer in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "], got '" + text + "'");
  return value;
}

}  // namespace swarmsense

namespace swarmsense {

uint64_t CliArgs::Unsigned(const std::string& flag, uint64_t def) const {
  if (!Has(flag)) return def;
  const std::string text = Get(flag, "");
  char* end = nullptr;
  errno = 0;
  const unsigned long long value = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || *end != '\0' || errno == ERANGE)
    throw InputError("--" + flag + " must be an integer in [0, 18446744073709551615], got '" +
                     text + "'");
  return value;
}

}  // namespace swarmsense
