#include "src/run/slurm_options.h"

#include <cctype>
#include <vector>

#include "src/core/quoted_value.h"

namespace swarmsense {

namespace {

// True for a non-empty run of decimal digits.
bool Digits(const std::string& text) {
  if (text.empty() || text.size() > 9) return false;
  for (char c : text)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

// The ':'-separated fields of `text`.
std::vector<std::string> Fields(const std::string& text) {
  std::vector<std::string> fields(1);
  for (char c : text) {
    if (c == ':')
      fields.emplace_back();
    else
      fields.back() += c;
  }
  return fields;
}

// True for SLURM's time formats (sbatch --time): MINUTES, MINUTES:SECONDS,
// HOURS:MINUTES:SECONDS, DAYS-HOURS, DAYS-HOURS:MINUTES, DAYS-HOURS:MINUTES:SECONDS, with
// every field after the first below 60 (below 24 for hours after days), and not zero in all.
bool IsSlurmTime(const std::string& text) {
  if (text == "UNLIMITED" || text == "INFINITE") return true;
  const size_t dash = text.find('-');
  const bool days = dash != std::string::npos;
  if (days && !Digits(text.substr(0, dash))) return false;
  const std::vector<std::string> fields = Fields(days ? text.substr(dash + 1) : text);
  if (fields.size() > 3) return false;
  long total = days ? std::stol(text.substr(0, dash)) : 0;
  for (size_t i = 0; i < fields.size(); ++i) {
    if (!Digits(fields[i])) return false;
    const long value = std::stol(fields[i]);
    const bool hours = days && i == 0;
    if ((i > 0 && value >= 60) || (hours && value >= 24)) return false;
    total += value;
  }
  return total > 0;
}

// True for a partition or account name: letters, digits, '_', '.', '-' (and ',' between
// several partitions), at most 100 characters.
bool IsSlurmName(const std::string& text, bool list) {
  if (text.empty() || text.size() > 100 || text.front() == ',' || text.back() == ',') return false;
  for (char c : text)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-' ||
          (list && c == ',')))
      return false;
  return true;
}

}  // namespace

std::string SlurmTextProblem(const std::string& key, const std::string& value) {
  if (key == "time" && !IsSlurmTime(value))
    return "must be a SLURM time limit (MINUTES, MINUTES:SECONDS, HOURS:MINUTES:SECONDS, "
           "DAYS-HOURS, DAYS-HOURS:MINUTES, DAYS-HOURS:MINUTES:SECONDS or UNLIMITED, e.g. "
           "'1-00:00:00' or '90'), got " +
           QuotedValue(value);
  if (key == "partition" && !IsSlurmName(value, true))
    return "must be a partition name (letters, digits, '_', '.', '-'; ',' between several), "
           "got " +
           QuotedValue(value);
  if (key == "account" && !IsSlurmName(value, false))
    return "must be an account name (letters, digits, '_', '.', '-'), got " + QuotedValue(value);
  return "";
}

SlurmOptions ReadSlurmSection(ConfigNode node) {
  SlurmOptions o;
  // the text options, only when given (empty: the cluster's defaults)
  for (auto [key, field] : {std::pair{"partition", &o.partition}, std::pair{"account", &o.account},
                            std::pair{"time", &o.time}}) {
    const std::optional<std::string> value = node.OptionalText(key);
    if (!value) continue;
    const std::string problem = SlurmTextProblem(key, *value);
    if (!problem.empty()) node.Fail(key, problem);
    *field = *value;
  }
  o.cpus_per_task =
      static_cast<int>(node.Integer("cpus_per_task", o.cpus_per_task, 1, kMaxSlurmCpusPerTask));
  o.ranks = static_cast<int>(node.Integer("ranks", o.ranks, 1, kMaxSlurmRanks));
  return o;
}

}  // namespace swarmsense
