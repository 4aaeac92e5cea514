#include "src/run/post_evaluation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "src/core/files.h"
#include "src/core/rng.h"
#include "src/run/interruptible_runner.h"

namespace swarmsense {

uint64_t PostEvaluationSeed(uint64_t master, int sample) {
  return DeriveSeed(master, RngPurpose::kPostEvaluation, {static_cast<uint64_t>(sample)});
}

Statistics Describe(std::vector<double> values) {
  Statistics s;
  if (values.empty()) return s;
  const size_t n = values.size();
  double sum = 0;
  for (double v : values) sum += v;
  s.mean = sum / n;
  double squares = 0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.sd = n > 1 ? std::sqrt(squares / (n - 1)) : 0.0;
  // order statistics
  std::sort(values.begin(), values.end());
  s.min = values.front();
  s.max = values.back();
  s.median = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  return s;
}

std::vector<TrialResult> PostEvaluate(const Scenario& scenario, const Genome& genome, int samples,
                                      uint64_t seed, ThreadPool& pool) {
  std::vector<uint64_t> seeds(samples);
  for (int k = 0; k < samples; ++k) seeds[k] = PostEvaluationSeed(seed, k);
  InterruptibleRunner runner(scenario, pool);
  return runner.Run(std::span<const Genome>(&genome, 1), seeds);
}

std::string EvaluationCsv(const Scenario& scenario, const std::vector<TrialResult>& trials) {
  std::ostringstream out;
  out << "sample,seed,fitness";
  for (const std::string& name : scenario.TermNames()) out << "," << name;
  out << ",failed\n";
  for (size_t k = 0; k < trials.size(); ++k) {
    out << k << "," << trials[k].seed << "," << ExactDouble(trials[k].fitness);
    for (double term : trials[k].terms) out << "," << ExactDouble(term);
    out << "," << (trials[k].failed ? 1 : 0) << "\n";
  }
  return out.str();
}

// `value` with every digit, or with 6 significant ones ("0.0142357", "11", "9.70213e-06").
static std::string SummaryNumber(double value, SummaryDigits digits) {
  if (digits == SummaryDigits::kExact) return ExactDouble(value);
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", value);
  return text;
}

// "name: {mean: .., sd: .., median: .., min: .., max: ..}" for the fitness and every term.
static void SummaryBlock(std::ostringstream& out, const Scenario& scenario,
                         const std::vector<const TrialResult*>& trials, const std::string& indent,
                         SummaryDigits digits) {
  auto line = [&](const std::string& name, std::vector<double> values) {
    const Statistics s = Describe(std::move(values));
    const auto n = [digits](double v) { return SummaryNumber(v, digits); };
    out << indent << name << ": {mean: " << n(s.mean) << ", sd: " << n(s.sd)
        << ", median: " << n(s.median) << ", min: " << n(s.min) << ", max: " << n(s.max) << "}\n";
  };
  std::vector<double> fitness;
  for (const TrialResult* t : trials) fitness.push_back(t->fitness);
  line("fitness", fitness);
  const std::vector<std::string> names = scenario.TermNames();
  for (size_t i = 0; i < names.size(); ++i) {
    std::vector<double> values;
    for (const TrialResult* t : trials) values.push_back(t->terms.at(i));
    line(names[i], values);
  }
}

std::string EvaluationSummary(const Scenario& scenario, const std::vector<TrialResult>& trials,
                              const std::string& genome_path, SummaryDigits digits) {
  std::ostringstream out;
  out << "# post-evaluation of " << genome_path << "\n";
  out << "samples: " << trials.size() << "\n";
  out << "failed: " << std::count_if(trials.begin(), trials.end(), [](const TrialResult& t) {
    return t.failed;
  }) << "\n";
  std::vector<const TrialResult*> all;
  for (const TrialResult& t : trials) all.push_back(&t);
  SummaryBlock(out, scenario, all, "", digits);
  if (scenario.Conditions() == 1) return out.str();
  // the same statistics per condition
  out << "conditions:\n";
  for (int c = 0; c < scenario.Conditions(); ++c) {
    std::vector<const TrialResult*> some;
    for (const TrialResult& t : trials)
      if (t.sample % scenario.Conditions() == c) some.push_back(&t);
    out << "  \"" << scenario.ConditionName(c) << "\":\n    samples: " << some.size() << "\n";
    SummaryBlock(out, scenario, some, "    ", digits);
  }
  return out.str();
}

}  // namespace swarmsense
