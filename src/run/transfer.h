// Transfer testing: the same genome and post-evaluation seeds under several dynamics
// fidelities, each compared with the fidelity it was evolved in.
//
//   transfer.csv: fidelity,samples,failed,mean,sd,median,drop_percent,u,p,effect
// drop_percent = 100 (mean_evolved - mean) / |mean_evolved|; u, p, effect: Mann-Whitney U of
// this fidelity's fitnesses against the evolved fidelity's (src/stats/mann_whitney.h).
#pragma once

#include <string>
#include <vector>

#include "src/eval/scenario.h"
#include "src/run/post_evaluation.h"
#include "src/stats/mann_whitney.h"

namespace swarmsense {

struct TransferRow {
  std::string fidelity;
  std::vector<TrialResult> trials;
  Statistics fitness;
  int failed = 0;
  double drop_percent = 0;
  MannWhitney test;
};

// One row from a fidelity's trials, compared with `evolved` (the evolved fidelity's row; pass
// the row itself to compare a fidelity with itself).
TransferRow CompareTransfer(const std::string& fidelity, std::vector<TrialResult> trials,
                            const TransferRow* evolved);

// transfer.csv, and the same as a short text table.
std::string TransferCsv(const std::vector<TransferRow>& rows);
std::string TransferTable(const std::vector<TransferRow>& rows);
// A row's CSV fields after its name, from `samples` to `effect` and the line's end; the text
// table with `heading` over the names, `width` characters wide (robustness sweeps share both).
std::string TransferCsvFields(const TransferRow& row);
std::string TransferTable(const std::vector<TransferRow>& rows, const std::string& heading,
                          int width);

}  // namespace swarmsense
