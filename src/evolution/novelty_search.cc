#include "src/evolution/novelty_search.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "src/core/input_error.h"
#include "src/core/rng.h"
#include "src/evolution/ga.h"
#include "src/evolution/state_text.h"

namespace swarmsense {

namespace {

double Distance(const Descriptor& a, const Descriptor& b) {
  double sum = 0;
  for (size_t j = 0; j < a.size(); ++j) sum += (a[j] - b[j]) * (a[j] - b[j]);
  return std::sqrt(sum);
}

// `values` min-max scaled to [0, 1]; all 0 when they are all equal.
std::vector<double> MinMaxScaled(std::vector<double> values) {
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  const double low = *lo, span = *hi - *lo;
  for (double& v : values) v = span > 0 ? (v - low) / span : 0.0;
  return values;
}

}  // namespace

double NoveltyScore(size_t i, const std::vector<Descriptor>& points,
                    const std::vector<Descriptor>& archive, int k) {
  std::vector<double> distances;
  for (size_t j = 0; j < points.size(); ++j)
    if (j != i) distances.push_back(Distance(points[i], points[j]));
  for (const Descriptor& a : archive) distances.push_back(Distance(points[i], a));
  const size_t nearest = std::min(distances.size(), static_cast<size_t>(k));
  if (nearest == 0) return 0;
  std::partial_sort(distances.begin(), distances.begin() + nearest, distances.end());
  double sum = 0;
  for (size_t j = 0; j < nearest; ++j) sum += distances[j];
  return sum / nearest;
}

NoveltySearch::NoveltySearch(const EvolutionConfig& config, int length, uint64_t seed,
                             const std::vector<DescriptorAxis>& axes)
    : config_(config),
      seed_(seed),
      axes_(axes),
      population_(InitialPopulation(config, length, seed)) {}

Descriptor NoveltySearch::Scaled(const Descriptor& d) const {
  Descriptor s(d.size());
  for (size_t a = 0; a < d.size(); ++a) s[a] = (d[a] - axes_[a].lo) / (axes_[a].hi - axes_[a].lo);
  return s;
}

void NoveltySearch::Tell(int generation, std::span<const double> fitness,
                         std::span<const Descriptor> descriptors) {
  if (descriptors.size() != population_.size() || fitness.size() != population_.size())
    throw std::logic_error("novelty search: a fitness and a descriptor per genome are needed");
  const NoveltyConfig& nc = config_.novelty;
  // novelty against the generation and the archive (before this generation's additions)
  std::vector<Descriptor> points;
  for (const Descriptor& d : descriptors) points.push_back(Scaled(d));
  std::vector<double> novelty(points.size());
  for (size_t i = 0; i < points.size(); ++i) novelty[i] = NoveltyScore(i, points, archive_, nc.k);
  // the score the GA ranks by
  const std::vector<double> n = MinMaxScaled(novelty);
  const std::vector<double> f = MinMaxScaled({fitness.begin(), fitness.end()});
  std::vector<double> score(points.size());
  for (size_t i = 0; i < score.size(); ++i)
    score[i] = (1 - nc.fitness_weight) * n[i] + nc.fitness_weight * f[i];
  // random additions to the archive: distinct genomes, picked by a partial shuffle
  Rng rng(DeriveSeed(seed_, RngPurpose::kArchive, {static_cast<uint64_t>(generation)}));
  std::vector<size_t> order(points.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  const size_t add = std::min(order.size(), static_cast<size_t>(nc.archive_per_generation));
  for (size_t i = 0; i < add; ++i) {
    std::swap(order[i], order[i + rng.Below(order.size() - i)]);
    archive_.push_back(points[order[i]]);
  }
  population_ = NextGeneration(population_, RankByFitness(score), config_, seed_, generation);
}

std::string NoveltySearch::State() const {
  StateWriter w;
  w.Value("archive", static_cast<double>(archive_.size()));
  for (const Descriptor& d : archive_) w.Values("point", d);
  return w.Text();
}

void NoveltySearch::Restore(int generation, std::vector<Genome> population,
                            const std::string& state, const std::string& where) {
  StateReader r(state, where);
  // exactly archive_per_generation points per generation done (fewer if the population is)
  const size_t expected = static_cast<size_t>(generation) *
                          std::min(config_.population, config_.novelty.archive_per_generation);
  if (r.Value("archive") != static_cast<double>(expected))
    r.Fail("the archive must hold " + std::to_string(expected) + " points");
  archive_.clear();
  for (size_t i = 0; i < expected; ++i) archive_.push_back(r.Values("point", axes_.size()));
  r.Finish();
  population_ = std::move(population);
}

}  // namespace swarmsense
