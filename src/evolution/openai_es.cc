#include "src/evolution/openai_es.h"

#include <algorithm>
#include <cmath>

#include "src/core/input_error.h"
#include "src/core/rng.h"
#include "src/evolution/ga.h"
#include "src/evolution/state_text.h"

namespace swarmsense {

namespace {

constexpr double kBeta1 = 0.9, kBeta2 = 0.999, kAdamEpsilon = 1e-8;

}  // namespace

std::vector<double> CentredRanks(std::span<const double> fitness) {
  // RankByFitness orders best first, ties by lower index: reversed, worst first
  const std::vector<int> order = RankByFitness(fitness);
  const size_t n = fitness.size();
  std::vector<double> ranks(n, 0.0);
  if (n < 2) return ranks;
  for (size_t position = 0; position < n; ++position)
    ranks[order[position]] = static_cast<double>(n - 1 - position) / (n - 1) - 0.5;
  return ranks;
}

OpenAiEs::OpenAiEs(const EvolutionConfig& config, int length, uint64_t seed)
    : config_(config), n_(length), seed_(seed) {
  // theta_0: the GA's first genome of generation 0
  EvolutionConfig one = config;
  one.population = 1;
  theta_ = InitialPopulation(one, length, seed)[0];
  first_moment_.assign(n_, 0.0);
  second_moment_.assign(n_, 0.0);
  Sample(0);
}

std::vector<double> OpenAiEs::Perturbed(int i) const {
  const double sign = i % 2 == 0 ? 1.0 : -1.0;
  std::vector<double> x(n_);
  for (int j = 0; j < n_; ++j)
    x[j] = theta_[j] + sign * config_.openai_es.noise_sd * eps_[i / 2][j];
  return x;
}

void OpenAiEs::Sample(int generation) {
  const int pairs = config_.population / 2;
  eps_.assign(pairs, std::vector<double>(n_));
  population_.clear();
  for (int k = 0; k < pairs; ++k) {
    Rng rng(DeriveSeed(seed_, RngPurpose::kOptimizerSample,
                       {static_cast<uint64_t>(generation), static_cast<uint64_t>(k)}));
    for (double& e : eps_[k]) e = rng.Normal();
    // the mirrored pair, clamped for evaluation
    for (int i : {2 * k, 2 * k + 1}) {
      Genome g = Perturbed(i);
      for (double& gene : g) gene = std::clamp(gene, -config_.gene_limit, config_.gene_limit);
      population_.push_back(std::move(g));
    }
  }
}

void OpenAiEs::Tell(int generation, std::span<const double> fitness,
                    std::span<const Descriptor> /*descriptors*/) {
  const OpenAiEsConfig& o = config_.openai_es;
  // gradient from centred ranks of the mirrored pairs, with weight decay
  const std::vector<double> ranks = CentredRanks(fitness);
  std::vector<double> gradient(n_, 0.0);
  for (size_t k = 0; k < eps_.size(); ++k) {
    const double difference = ranks[2 * k] - ranks[2 * k + 1];
    for (int j = 0; j < n_; ++j) gradient[j] += difference * eps_[k][j];
  }
  for (int j = 0; j < n_; ++j)
    gradient[j] = gradient[j] / config_.population - o.weight_decay * theta_[j];
  // an ascent step: Adam with bias correction, or SGD with momentum (as in their code)
  steps_ += 1;
  const double step = o.adam ? o.learning_rate * std::sqrt(1 - std::pow(kBeta2, steps_)) /
                                   (1 - std::pow(kBeta1, steps_))
                             : o.learning_rate;
  for (int j = 0; j < n_; ++j) {
    if (o.adam) {
      first_moment_[j] = kBeta1 * first_moment_[j] + (1 - kBeta1) * gradient[j];
      second_moment_[j] = kBeta2 * second_moment_[j] + (1 - kBeta2) * gradient[j] * gradient[j];
      theta_[j] += step * first_moment_[j] / (std::sqrt(second_moment_[j]) + kAdamEpsilon);
    } else {
      first_moment_[j] = o.momentum * first_moment_[j] + (1 - o.momentum) * gradient[j];
      theta_[j] += step * first_moment_[j];
    }
    // theta stays where genomes can be
    theta_[j] = std::clamp(theta_[j], -config_.gene_limit, config_.gene_limit);
  }
  Sample(generation + 1);
}

std::string OpenAiEs::State() const {
  StateWriter w;
  w.Value("steps", steps_);
  w.Values("theta", theta_);
  w.Values("first_moment", first_moment_);
  w.Values("second_moment", second_moment_);
  return w.Text();
}

void OpenAiEs::Restore(int generation, std::vector<Genome> population, const std::string& state,
                       const std::string& where) {
  StateReader r(state, where);
  steps_ = r.Value("steps");
  if (steps_ != generation) r.Fail("steps must be the generations done");
  theta_ = r.Values("theta", n_);
  for (double t : theta_)
    if (std::fabs(t) > config_.gene_limit) r.Fail("theta leaves [-gene_limit, gene_limit]");
  first_moment_ = r.Values("first_moment", n_);
  second_moment_ = r.Values("second_moment", n_);
  // Adam's second moment is a mean of squares: below 0 its square root is NaN, and so is theta
  for (double v : second_moment_)
    if (!(v >= 0)) r.Fail("second_moment must be at least 0 (a mean of squared gradients)");
  r.Finish();
  // the pairs follow from theta and the seed; they must be the checkpoint's population
  Sample(generation);
  if (population != population_)
    throw InputError(where +
                     ": corrupt checkpoint: its population is not the one its OpenAI-ES "
                     "state samples in generation " +
                     std::to_string(generation));
}

}  // namespace swarmsense
