// A transfer card: how one genome fares in every fidelity of its task and in pseudo-realities
// of the fidelity it evolved in, each on the same post-evaluation seeds as the evolved-in
// fidelity (the baseline, the card's first row) and compared with it (docs/fidelities.md).
//
//   transfer_card.csv:  target,kind,mean,sd,drop,a12,a12_low,a12_high,p
// target: a fidelity or a reality's name; kind: fidelity | pseudo_reality; mean, sd (n - 1)
// of the fitness; drop = (baseline mean - mean) / |baseline mean| (nan for a baseline mean
// of 0); a12 = Vargha-Delaney A of the target against the baseline, P(target > baseline) +
// P(tie) / 2 (Mann-Whitney's effect, src/stats/mann_whitney.h), with a 95 % percentile
// bootstrap interval from kCardResamples resamples of the sample indices (the pairs share a
// seed, so a pair is resampled whole), drawn from the card's seed; p the two-sided
// Mann-Whitney p. The baseline row has drop 0, a12 = a12_low = a12_high = 0.5, p = 1.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "src/physics/pseudo_reality.h"
#include "src/run/post_evaluation.h"

namespace swarmsense {

// Bootstrap resamples of every A12 interval.
inline constexpr int kCardResamples = 2000;

// Most pseudo-realities a card takes (each is a compiled copy of the scenario).
inline constexpr int kMaxCardRealities = 100;

struct CardRow {
  std::string target;  // "kinematic", "reality_03", ...
  std::string kind;    // "fidelity" or "pseudo_reality"
  Statistics fitness;
  double drop = 0;
  double a12 = 0.5, a12_low = 0.5, a12_high = 0.5;
  double p = 1;
  double seconds = 0;  // wall time of the target's trials (the terminal table only)
};

// A12 of `target` against `baseline` (the same length, pair k on the same seed) and its 95 %
// interval: the 2.5 and 97.5 percentiles (linear between order statistics, as numpy) of A12
// over `resamples` resamples of the indices, drawn with Rng(seed).
struct A12Interval {
  double a12 = 0.5, low = 0.5, high = 0.5;
};
A12Interval PairedA12Interval(std::span<const double> target, std::span<const double> baseline,
                              int resamples, uint64_t seed);

// The id that tells a card's bootstrap streams from its realities' draws.
inline constexpr uint64_t kCardBootstrapStream = uint64_t{1} << 32;

// Row `row` of a card: `target` against `baseline` (empty: the baseline row itself), its
// interval drawn from DeriveSeed(seed, kPseudoReality, {kCardBootstrapStream, row}).
CardRow MakeCardRow(const std::string& target, const std::string& kind, int row,
                    std::span<const double> fitness, std::span<const double> baseline,
                    uint64_t seed);

// transfer_card.csv (every digit) and a short text table (with each target's seconds).
std::string TransferCardCsv(const std::vector<CardRow>& rows);
std::string TransferCardTable(const std::vector<CardRow>& rows);

// What transfer_card.yaml records: where the card came from and every reality's draw.
struct CardRecord {
  std::string run_dir, genome, scenario, evolved_fidelity;
  int samples = 0;  // per condition
  uint64_t seed = 1;
  std::vector<DrawnReality> realities;
};
std::string TransferCardYaml(const CardRecord& record);
// Reads a transfer_card.yaml back (InputError naming the file and key when it is not one).
CardRecord ReadTransferCardYaml(const std::string& path);

}  // namespace swarmsense
