// Robustness under faults: one genome post-evaluated at every level of one fault key, on the
// same post-evaluation seeds, each level compared with the first (normally 0: no fault).
//
//   robustness_<key>.csv: key,level,samples,failed,mean,sd,median,drop_percent,u,p,effect
// drop_percent = 100 (mean_first - mean) / |mean_first|; u, p, effect: Mann-Whitney U of the
// level's fitnesses against the first level's (src/stats/mann_whitney.h, as transfer.csv).
#pragma once

#include <string>
#include <vector>

#include "src/run/experiment_config.h"
#include "src/run/transfer.h"

namespace swarmsense {

// `--sweep KEY=v1,v2,...`: a key of the faults section (with or without "faults.") and its
// levels, at least two, the first the reference.
struct FaultSweep {
  std::string key;  // e.g. "communication.loss" (no "faults." prefix)
  std::vector<std::string> levels;
  // The override of level i: "faults.<key>" = levels[i], named "--sweep KEY=LEVEL".
  ConfigOverride Override(size_t i) const {
    return {"faults." + key, levels[i], "--sweep " + key + "=" + levels[i]};
  }
};

// Most levels a sweep takes: each is a compiled copy of the scenario (about 5 ms and 130 kB;
// 10,000 took 52 s and 1.3 GB before the first trial).
inline constexpr size_t kMaxSweepLevels = 100;

// Parses a --sweep value (2..kMaxSweepLevels levels); InputError naming --sweep and what is
// allowed.
FaultSweep ParseFaultSweep(const std::string& text);

// The CSV of a sweep's rows (one per level, rows[0] the reference) and a short text table.
std::string RobustnessCsv(const FaultSweep& sweep, const std::vector<TransferRow>& rows);
std::string RobustnessTable(const FaultSweep& sweep, const std::vector<TransferRow>& rows);

}  // namespace swarmsense
