#include "src/run/transfer.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "src/core/files.h"

namespace swarmsense {

static std::vector<double> Fitnesses(const std::vector<TrialResult>& trials) {
  std::vector<double> values;
  for (const TrialResult& t : trials) values.push_back(t.fitness);
  return values;
}

TransferRow CompareTransfer(const std::string& fidelity, std::vector<TrialResult> trials,
                            const TransferRow* evolved) {
  TransferRow row;
  row.fidelity = fidelity;
  row.trials = std::move(trials);
  const std::vector<double> mine = Fitnesses(row.trials);
  row.fitness = Describe(mine);
  for (const TrialResult& t : row.trials) row.failed += t.failed ? 1 : 0;
  // against the evolved fidelity (itself for the first row)
  const std::vector<double> base = evolved ? Fitnesses(evolved->trials) : mine;
  const double base_mean = evolved ? evolved->fitness.mean : row.fitness.mean;
  row.drop_percent =
      base_mean == 0 ? 0.0 : 100.0 * (base_mean - row.fitness.mean) / std::fabs(base_mean);
  row.test = MannWhitneyU(mine, base);
  return row;
}

std::string TransferCsvFields(const TransferRow& r) {
  std::ostringstream out;
  out << r.trials.size() << "," << r.failed << "," << ExactDouble(r.fitness.mean) << ","
      << ExactDouble(r.fitness.sd) << "," << ExactDouble(r.fitness.median) << ","
      << ExactDouble(r.drop_percent) << "," << ExactDouble(r.test.u) << "," << ExactDouble(r.test.p)
      << "," << ExactDouble(r.test.effect) << "\n";
  return out.str();
}

std::string TransferCsv(const std::vector<TransferRow>& rows) {
  std::string out = "fidelity,samples,failed,mean,sd,median,drop_percent,u,p,effect\n";
  for (const TransferRow& r : rows) out += r.fidelity + "," + TransferCsvFields(r);
  return out;
}

std::string TransferTable(const std::vector<TransferRow>& rows, const std::string& heading,
                          int width) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof(line), "%-*s %8s %12s %12s %9s %10s %10s\n", width, heading.c_str(),
                "samples", "mean", "sd", "drop", "U", "p");
  out << line;
  for (const TransferRow& r : rows) {
    std::snprintf(line, sizeof(line), "%-*s %8zu %12.5g %12.5g %8.1f%% %10.1f %10.3g\n", width,
                  r.fidelity.c_str(), r.trials.size(), r.fitness.mean, r.fitness.sd, r.drop_percent,
                  r.test.u, r.test.p);
    out << line;
  }
  return out.str();
}

std::string TransferTable(const std::vector<TransferRow>& rows) {
  return TransferTable(rows, "fidelity", 10);
}

}  // namespace swarmsense
