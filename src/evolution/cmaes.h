// CMA-ES, full covariance (`cmaes`) or diagonal (`sep_cmaes`), maximising fitness.
//
// Full: Hansen, "The CMA Evolution Strategy: A Tutorial" (arXiv:1604.00772, 2016), Table 1
// and the algorithm summary of its appendix A, with negative recombination weights (active
// CMA) and c_m = 1. Separable: Ros & Hansen, "A Simple Modification in CMA-ES Achieving Linear
// Time and Space Complexity" (PPSN 2008): C kept diagonal, c_1 and c_mu multiplied by
// (n + 2) / 3, positive weights only. No restarts.
//
// Generation g samples z_k = N(0, I) from DeriveSeed(seed, kOptimizerSample, {g, k}),
// y_k = B D z_k, x_k = m + sigma y_k; the genome evaluated is x_k clamped to
// [-gene_limit, gene_limit], while the update uses the sampled x_k (the clamped copy is what
// the run folder records). m_0 = 0 and sigma_0 = evolution.initial_sd, so generation 0 has the
// GA's distribution N(0, initial_sd^2) per gene. The state (m, sigma, C, p_sigma, p_c) is
// checkpointed; B and D are recomputed from C, the samples from the seed.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "src/evolution/optimizer.h"

namespace swarmsense {

// Most genes full CMA-ES takes: its covariance has genes^2 entries and is decomposed (about
// 9 genes^3 operations) every generation, between trials, where no signal is answered.
inline constexpr int kMaxFullCmaesGenes = 1000;

// The strategy parameters of the tutorial's Table 1 for dimension n and population lambda.
struct CmaesParameters {
  int lambda = 0, mu = 0;
  std::vector<double> weights;  // lambda weights: mu positive (sum 1), then negative or zero
  double mu_eff = 0;            // variance effective selection mass of the positive weights
  double c_sigma = 0, d_sigma = 0, c_c = 0, c_1 = 0, c_mu = 0;
  double chi_n = 0;  // E||N(0, I)|| ~ sqrt(n) (1 - 1/(4n) + 1/(21 n^2))
};

// Hansen's defaults; lambda <= 0 means 4 + floor(3 ln n). `separable`: Ros & Hansen's rates.
CmaesParameters CmaesDefaults(int n, int lambda, bool separable);

// The tutorial's default population 4 + floor(3 ln n).
int CmaesDefaultPopulation(int n);

class Cmaes : public Optimizer {
 public:
  Cmaes(const EvolutionConfig& config, int length, uint64_t seed, bool separable);

  const std::vector<Genome>& Population() const override { return population_; }
  void Tell(int generation, std::span<const double> fitness,
            std::span<const Descriptor> descriptors) override;
  std::string State() const override;
  void Restore(int generation, std::vector<Genome> population, const std::string& state,
               const std::string& where) override;

  // For tests: the distribution and the current generation's steps y_k (column k).
  const Eigen::VectorXd& mean() const { return mean_; }
  double sigma() const { return sigma_; }
  const Eigen::MatrixXd& steps() const { return y_; }
  const CmaesParameters& parameters() const { return p_; }

 private:
  void Decompose();                                          // B and D from C
  Eigen::VectorXd InvSqrtC(const Eigen::VectorXd& y) const;  // C^-1/2 y = B D^-1 B^T y
  void Sample(int generation);  // y_k and the population of `generation`

  EvolutionConfig config_;
  int n_;
  uint64_t seed_;
  bool separable_;
  CmaesParameters p_;
  Eigen::VectorXd mean_, p_sigma_, p_c_;
  double sigma_;
  Eigen::MatrixXd c_;  // covariance, n x n (full) or n x 1, its diagonal (separable)
  Eigen::MatrixXd b_;  // eigenvectors of C (full only)
  Eigen::VectorXd d_;  // square roots of its eigenvalues (separable: of its diagonal)
  Eigen::MatrixXd y_;  // column k: y_k of the current generation
  std::vector<Genome> population_;
};

}  // namespace swarmsense
