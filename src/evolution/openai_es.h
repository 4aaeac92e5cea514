// OpenAI-ES: Salimans, Ho, Chen, Sidor & Sutskever, "Evolution Strategies as a Scalable
// Alternative to Reinforcement Learning" (arXiv:1703.03864, 2017), maximising fitness.
//
// A mean theta; generation g draws population / 2 directions eps_k = N(0, I) from
// DeriveSeed(seed, kOptimizerSample, {g, k}) and evaluates the mirrored (antithetic) pair
// genome 2k = theta + noise_sd eps_k, genome 2k + 1 = theta - noise_sd eps_k, each clamped to
// [-gene_limit, gene_limit] (the update uses the unclamped eps_k). Fitnesses are replaced by
// centred ranks in [-0.5, 0.5]; the gradient estimate is
//   g = sum_k (r_2k - r_2k+1) eps_k / population - weight_decay theta
// (their code's normalisation), and Adam (beta1 0.9, beta2 0.999, eps 1e-8) or SGD with
// momentum steps theta up it by `learning_rate`. theta_0 is the GA's first genome of
// generation 0 (genes N(0, initial_sd^2), clamped). Only seeds and fitnesses need to cross
// MPI ranks. The state (theta, Adam's or SGD's moments, its step count) is checkpointed.
#pragma once

#include <cstdint>
#include <vector>

#include "src/evolution/optimizer.h"

namespace swarmsense {

// Centred ranks (Salimans et al.): rank 0 (worst) .. n-1 (best) mapped to r / (n - 1) - 0.5;
// equal fitness: the lower index ranks higher (as RankByFitness).
std::vector<double> CentredRanks(std::span<const double> fitness);

class OpenAiEs : public Optimizer {
 public:
  OpenAiEs(const EvolutionConfig& config, int length, uint64_t seed);

  const std::vector<Genome>& Population() const override { return population_; }
  void Tell(int generation, std::span<const double> fitness,
            std::span<const Descriptor> descriptors) override;
  std::string State() const override;
  void Restore(int generation, std::vector<Genome> population, const std::string& state,
               const std::string& where) override;

  // For tests: the mean and the unclamped perturbation of genome i (theta +- sigma eps).
  const std::vector<double>& theta() const { return theta_; }
  std::vector<double> Perturbed(int i) const;

 private:
  void Sample(int generation);

  EvolutionConfig config_;
  int n_;
  uint64_t seed_;
  std::vector<double> theta_;
  std::vector<double> first_moment_, second_moment_;  // Adam's m and v; SGD: velocity in m
  double steps_ = 0;                                  // Adam's t
  std::vector<std::vector<double>> eps_;              // directions of the current generation
  std::vector<Genome> population_;
};

}  // namespace swarmsense
