#include "src/run/transfer_card.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/core/rng.h"
#include "src/stats/mann_whitney.h"

namespace swarmsense {

namespace {

// The q-quantile of sorted `values`, linear between order statistics (numpy's default).
double Quantile(const std::vector<double>& values, double q) {
  const double at = q * static_cast<double>(values.size() - 1);
  const size_t low = static_cast<size_t>(std::floor(at));
  const size_t high = std::min(low + 1, values.size() - 1);
  return values[low] + (at - static_cast<double>(low)) * (values[high] - values[low]);
}

// A YAML string scalar, double-quoted.
std::string Quoted(const std::string& text) {
  YAML::Emitter out;
  out << YAML::DoubleQuoted << text;
  return out.c_str();
}

}  // namespace

A12Interval PairedA12Interval(std::span<const double> target, std::span<const double> baseline,
                              int resamples, uint64_t seed) {
  A12Interval interval;
  interval.a12 = MannWhitneyU(target, baseline).effect;
  // resample the pairs (index k ran on the same seed in both), A12 of each resample
  const size_t n = target.size();
  Rng rng(seed);
  std::vector<double> a12s(resamples), x(n), y(n);
  for (int b = 0; b < resamples; ++b) {
    for (size_t i = 0; i < n; ++i) {
      const size_t k = rng.Below(n);
      x[i] = target[k], y[i] = baseline[k];
    }
    a12s[b] = MannWhitneyU(x, y).effect;
  }
  std::sort(a12s.begin(), a12s.end());
  interval.low = Quantile(a12s, 0.025);
  interval.high = Quantile(a12s, 0.975);
  return interval;
}

CardRow MakeCardRow(const std::string& target, const std::string& kind, int row,
                    std::span<const double> fitness, std::span<const double> baseline,
                    uint64_t seed) {
  CardRow r;
  r.target = target;
  r.kind = kind;
  r.fitness = Describe(std::vector<double>(fitness.begin(), fitness.end()));
  if (baseline.empty()) return r;  // the baseline itself
  // the relative loss, the effect size and its interval, the test
  const double base_mean = Describe(std::vector<double>(baseline.begin(), baseline.end())).mean;
  r.drop = base_mean == 0 ? std::numeric_limits<double>::quiet_NaN()
                          : (base_mean - r.fitness.mean) / std::fabs(base_mean);
  const uint64_t stream = DeriveSeed(seed, RngPurpose::kPseudoReality,
                                     {kCardBootstrapStream, static_cast<uint64_t>(row)});
  const A12Interval a12 = PairedA12Interval(fitness, baseline, kCardResamples, stream);
  r.a12 = a12.a12, r.a12_low = a12.low, r.a12_high = a12.high;
  r.p = MannWhitneyU(fitness, baseline).p;
  return r;
}

std::string TransferCardCsv(const std::vector<CardRow>& rows) {
  std::ostringstream out;
  out << "target,kind,mean,sd,drop,a12,a12_low,a12_high,p\n";
  for (const CardRow& r : rows)
    out << r.target << "," << r.kind << "," << ExactDouble(r.fitness.mean) << ","
        << ExactDouble(r.fitness.sd) << "," << ExactDouble(r.drop) << "," << ExactDouble(r.a12)
        << "," << ExactDouble(r.a12_low) << "," << ExactDouble(r.a12_high) << ","
        << ExactDouble(r.p) << "\n";
  return out.str();
}

std::string TransferCardTable(const std::vector<CardRow>& rows) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof(line), "%-12s %-15s %11s %11s %8s %6s %15s %9s %8s\n", "target",
                "kind", "mean", "sd", "drop", "A12", "95 % interval", "p", "seconds");
  out << line;
  for (const CardRow& r : rows) {
    std::snprintf(line, sizeof(line),
                  "%-12s %-15s %11.5g %11.5g %7.1f%% %6.3f  [%5.3f, %5.3f] %9.3g %8.2f\n",
                  r.target.c_str(), r.kind.c_str(), r.fitness.mean, r.fitness.sd, 100 * r.drop,
                  r.a12, r.a12_low, r.a12_high, r.p, r.seconds);
    out << line;
  }
  return out.str();
}

std::string TransferCardYaml(const CardRecord& record) {
  std::ostringstream out;
  out << "# swarmsense transfer-card: every pseudo-reality's draw (src/physics/pseudo_reality.h);\n"
         "# transfer-card RUN_DIR --reality NAME re-runs one from this file\n"
      << "run: " << Quoted(record.run_dir) << "\n"
      << "genome: " << Quoted(record.genome) << "\n"
      << "scenario: " << record.scenario << "\n"
      << "evolved_fidelity: " << record.evolved_fidelity << "\n"
      << "samples: " << record.samples << "  # per condition, the run's post-evaluation seeds\n"
      << "seed: " << record.seed << "  # of the realities' draws and the bootstrap\n"
      << "bootstrap_resamples: " << kCardResamples << "\n"
      << "realities:" << (record.realities.empty() ? " []" : "") << "\n";
  for (const DrawnReality& r : record.realities) {
    const PseudoReality& p = r.physics;
    out << "  - name: " << r.name << "\n"
        << "    seed: " << r.seed << "\n"
        << "    mass_scale: " << ExactDouble(p.mass_scale) << "\n"
        << "    gain: " << ExactDouble(p.gain) << "\n"
        << "    mismatch: " << ExactDouble(p.mismatch) << "\n"
        << "    friction_scale: " << ExactDouble(p.friction_scale) << "\n"
        << "    drag_scale: " << ExactDouble(p.drag_scale) << "\n"
        << "    sensor_noise: " << ExactDouble(r.sensor_noise) << "\n"
        << "    latency_steps: " << p.latency_steps << "\n";
  }
  return out.str();
}

CardRecord ReadTransferCardYaml(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& error) {
    throw InputError(path + ": not a transfer card's YAML (" + error.msg +
                     "); make one with swarmsense transfer-card RUN_DIR");
  }
  // every key a card writes, each of its type
  const auto need = [&path](const YAML::Node& node, const std::string& key) {
    if (!node.IsMap() || !node[key])
      throw InputError(
          path + ": " + key +
          " is missing; not a transfer card's YAML (swarmsense transfer-card RUN_DIR writes one)");
    return node[key];
  };
  CardRecord record;
  try {
    record.run_dir = need(root, "run").as<std::string>();
    record.genome = need(root, "genome").as<std::string>();
    record.scenario = need(root, "scenario").as<std::string>();
    record.evolved_fidelity = need(root, "evolved_fidelity").as<std::string>();
    record.samples = need(root, "samples").as<int>();
    record.seed = need(root, "seed").as<uint64_t>();
    for (const YAML::Node& node : need(root, "realities")) {
      DrawnReality r;
      r.name = need(node, "name").as<std::string>();
      r.seed = need(node, "seed").as<uint64_t>();
      r.physics.mass_scale = need(node, "mass_scale").as<double>();
      r.physics.gain = need(node, "gain").as<double>();
      r.physics.mismatch = need(node, "mismatch").as<double>();
      r.physics.friction_scale = need(node, "friction_scale").as<double>();
      r.physics.drag_scale = need(node, "drag_scale").as<double>();
      r.sensor_noise = need(node, "sensor_noise").as<double>();
      r.physics.latency_steps = need(node, "latency_steps").as<int>();
      record.realities.push_back(r);
    }
  } catch (const YAML::Exception& error) {
    throw InputError(path + ": a value of the wrong type (" + error.msg +
                     "); not a transfer card's YAML");
  }
  return record;
}

}  // namespace swarmsense
