#include "src/run/robustness.h"

#include <cstdio>
#include <sstream>

#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/core/quoted_value.h"

namespace swarmsense {

namespace {

constexpr const char* kSweepRule =
    "KEY=v1,v2,... with KEY a faults key (e.g. communication.loss) and at least two values, "
    "e.g. --sweep communication.loss=0,0.1,0.25,0.5";

// True for a dotted key of letters, digits and '_' ("communication.loss").
bool IsDottedKey(const std::string& key) {
  if (key.empty() || key.front() == '.' || key.back() == '.') return false;
  for (size_t i = 0; i < key.size(); ++i) {
    const char c = key[i];
    const bool word =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    if (!word && !(c == '.' && key[i - 1] != '.')) return false;
  }
  return true;
}

}  // namespace

FaultSweep ParseFaultSweep(const std::string& text) {
  const size_t equals = text.find('=');
  if (equals == std::string::npos)
    throw InputError("--sweep: must be " + std::string(kSweepRule) + ", got " + QuotedValue(text));
  FaultSweep sweep;
  sweep.key = text.substr(0, equals);
  if (sweep.key.rfind("faults.", 0) == 0) sweep.key = sweep.key.substr(7);
  if (!IsDottedKey(sweep.key))
    throw InputError("--sweep: bad key " + QuotedValue(text.substr(0, equals)) + ": must be " +
                     kSweepRule);
  // the levels, none empty
  std::stringstream list(text.substr(equals + 1));
  for (std::string level; std::getline(list, level, ',');) {
    if (level.empty())
      throw InputError("--sweep: an empty value in " + QuotedValue(text) + ": must be " +
                       kSweepRule);
    sweep.levels.push_back(level);
  }
  if (!text.empty() && text.back() == ',')
    throw InputError("--sweep: an empty value in " + QuotedValue(text) + ": must be " + kSweepRule);
  if (sweep.levels.size() < 2)
    throw InputError("--sweep: needs at least two values, got " + QuotedValue(text) + ": must be " +
                     kSweepRule);
  if (sweep.levels.size() > kMaxSweepLevels)
    throw InputError("--sweep: at most " + std::to_string(kMaxSweepLevels) +
                     " values (each is a compiled copy of the scenario), got " +
                     std::to_string(sweep.levels.size()) + "; sweep fewer levels, or in parts");
  return sweep;
}

std::string RobustnessCsv(const FaultSweep& sweep, const std::vector<TransferRow>& rows) {
  std::string out = "key,level,samples,failed,mean,sd,median,drop_percent,u,p,effect\n";
  for (const TransferRow& r : rows)
    out += sweep.key + "," + r.fidelity + "," + TransferCsvFields(r);
  return out;
}

std::string RobustnessTable(const FaultSweep& sweep, const std::vector<TransferRow>& rows) {
  return TransferTable(rows, sweep.key, 24);
}

}  // namespace swarmsense
