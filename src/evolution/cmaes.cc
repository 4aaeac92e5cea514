#include "src/evolution/cmaes.h"

#include <algorithm>
#include <cmath>

#include "src/core/input_error.h"
#include "src/core/rng.h"
#include "src/evolution/ga.h"
#include "src/evolution/state_text.h"

namespace swarmsense {

namespace {

// sigma never grows past this multiple of gene_limit: beyond it every sample is clamped anyway
constexpr double kSigmaCapPerLimit = 1e3;

std::span<const double> AsSpan(const Eigen::VectorXd& v) { return {v.data(), size_t(v.size())}; }
std::span<const double> AsSpan(const Eigen::MatrixXd& m) { return {m.data(), size_t(m.size())}; }

}  // namespace

int CmaesDefaultPopulation(int n) {
  return 4 + static_cast<int>(std::floor(3 * std::log(static_cast<double>(n))));
}

CmaesParameters CmaesDefaults(int n, int lambda, bool separable) {
  CmaesParameters p;
  p.lambda = lambda > 0 ? lambda : CmaesDefaultPopulation(n);
  p.mu = p.lambda / 2;
  const double N = n;
  // w'_i = ln((lambda + 1) / 2) - ln i (tutorial eq. 49); mu_eff of the positive ones
  std::vector<double> raw(p.lambda);
  double positive = 0, positive_squares = 0, negative = 0, negative_squares = 0;
  for (int i = 0; i < p.lambda; ++i) {
    raw[i] = std::log((p.lambda + 1) / 2.0) - std::log(i + 1.0);
    if (i < p.mu) {
      positive += raw[i];
      positive_squares += raw[i] * raw[i];
    } else {
      negative -= raw[i];
      negative_squares += raw[i] * raw[i];
    }
  }
  p.mu_eff = positive * positive / positive_squares;
  const double mu_eff_minus = negative_squares > 0 ? negative * negative / negative_squares : 0;
  // step-size control (eqs. 55, 56) and covariance rates (eqs. 56-58), alpha_cov = 2
  p.c_sigma = (p.mu_eff + 2) / (N + p.mu_eff + 5);
  p.d_sigma = 1 + 2 * std::max(0.0, std::sqrt((p.mu_eff - 1) / (N + 1)) - 1) + p.c_sigma;
  p.c_c = (4 + p.mu_eff / N) / (N + 4 + 2 * p.mu_eff / N);
  const double alpha_cov = 2;
  p.c_1 = alpha_cov / ((N + 1.3) * (N + 1.3) + p.mu_eff);
  p.c_mu = std::min(1 - p.c_1, alpha_cov * (p.mu_eff - 2 + 1 / p.mu_eff) /
                                   ((N + 2) * (N + 2) + alpha_cov * p.mu_eff / 2));
  if (separable) {
    // Ros & Hansen 2008: the diagonal learns (n + 2) / 3 times faster
    p.c_1 *= (N + 2) / 3;
    p.c_mu = std::min(1 - p.c_1, p.c_mu * (N + 2) / 3);
  }
  p.chi_n = std::sqrt(N) * (1 - 1 / (4 * N) + 1 / (21 * N * N));
  // positive weights sum to 1; negative ones (full CMA only) scaled as in eq. 53
  p.weights.assign(p.lambda, 0.0);
  for (int i = 0; i < p.mu; ++i) p.weights[i] = raw[i] / positive;
  if (!separable && negative > 0) {
    const double alpha_mu_minus = 1 + p.c_1 / p.c_mu;
    const double alpha_mu_eff_minus = 1 + 2 * mu_eff_minus / (p.mu_eff + 2);
    const double alpha_posdef_minus = (1 - p.c_1 - p.c_mu) / (N * p.c_mu);
    const double scale = std::min({alpha_mu_minus, alpha_mu_eff_minus, alpha_posdef_minus});
    for (int i = p.mu; i < p.lambda; ++i) p.weights[i] = scale * raw[i] / negative;
  }
  return p;
}

Cmaes::Cmaes(const EvolutionConfig& config, int length, uint64_t seed, bool separable)
    : config_(config),
      n_(length),
      seed_(seed),
      separable_(separable),
      p_(CmaesDefaults(length, config.population, separable)) {
  // m_0 = 0, sigma_0 = initial_sd, C_0 = I, paths 0
  mean_ = Eigen::VectorXd::Zero(n_);
  p_sigma_ = Eigen::VectorXd::Zero(n_);
  p_c_ = Eigen::VectorXd::Zero(n_);
  sigma_ = config.initial_sd;
  if (separable_)
    c_ = Eigen::MatrixXd::Ones(n_, 1);
  else
    c_ = Eigen::MatrixXd::Identity(n_, n_);
  Decompose();
  Sample(0);
}

void Cmaes::Decompose() {
  if (separable_) {
    d_ = c_.col(0).cwiseMax(1e-300).cwiseSqrt();
    return;
  }
  // C is symmetric by construction; its eigenvalues are kept positive
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(c_);
  b_ = solver.eigenvectors();
  d_ = solver.eigenvalues().cwiseMax(1e-300).cwiseSqrt();
}

Eigen::VectorXd Cmaes::InvSqrtC(const Eigen::VectorXd& y) const {
  if (separable_) return y.cwiseQuotient(d_);
  return b_ * (b_.transpose() * y).cwiseQuotient(d_);
}

void Cmaes::Sample(int generation) {
  y_.resize(n_, p_.lambda);
  population_.assign(p_.lambda, Genome(n_));
  for (int k = 0; k < p_.lambda; ++k) {
    // z_k ~ N(0, I) from its own stream; y_k = B D z_k
    Rng rng(DeriveSeed(seed_, RngPurpose::kOptimizerSample,
                       {static_cast<uint64_t>(generation), static_cast<uint64_t>(k)}));
    Eigen::VectorXd z(n_);
    for (int j = 0; j < n_; ++j) z(j) = rng.Normal();
    y_.col(k) =
        separable_ ? Eigen::VectorXd(d_.cwiseProduct(z)) : Eigen::VectorXd(b_ * d_.cwiseProduct(z));
    // the evaluated genome: x_k = m + sigma y_k, clamped
    for (int j = 0; j < n_; ++j)
      population_[k][j] =
          std::clamp(mean_(j) + sigma_ * y_(j, k), -config_.gene_limit, config_.gene_limit);
  }
}

void Cmaes::Tell(int generation, std::span<const double> fitness,
                 std::span<const Descriptor> /*descriptors*/) {
  const std::vector<int> ranking = RankByFitness(fitness);
  const double N = n_;
  // <y>_w over the mu best; the mean moves by sigma <y>_w (c_m = 1)
  Eigen::VectorXd y_w = Eigen::VectorXd::Zero(n_);
  for (int i = 0; i < p_.mu; ++i) y_w += p_.weights[i] * y_.col(ranking[i]);
  mean_ += sigma_ * y_w;
  // evolution paths, with h_sigma stalling p_c while p_sigma is long
  p_sigma_ = (1 - p_.c_sigma) * p_sigma_ +
             std::sqrt(p_.c_sigma * (2 - p_.c_sigma) * p_.mu_eff) * InvSqrtC(y_w);
  const double p_sigma_norm = p_sigma_.norm();
  const bool h_sigma =
      p_sigma_norm / std::sqrt(1 - std::pow(1 - p_.c_sigma, 2.0 * (generation + 1))) <
      (1.4 + 2 / (N + 1)) * p_.chi_n;
  p_c_ = (1 - p_.c_c) * p_c_ + (h_sigma ? std::sqrt(p_.c_c * (2 - p_.c_c) * p_.mu_eff) : 0.0) * y_w;
  // covariance: rank-one and rank-mu updates; negative weights scaled by n / |C^-1/2 y|^2
  const double delta = (h_sigma ? 0.0 : 1.0) * p_.c_c * (2 - p_.c_c);
  double weight_sum = 0;
  for (double w : p_.weights) weight_sum += w;
  const double keep = 1 + p_.c_1 * delta - p_.c_1 - p_.c_mu * weight_sum;
  Eigen::MatrixXd rank_mu = Eigen::MatrixXd::Zero(c_.rows(), c_.cols());
  for (int i = 0; i < p_.lambda; ++i) {
    double w = p_.weights[i];
    if (w == 0) continue;
    const auto y = y_.col(ranking[i]);
    if (w < 0) w *= N / InvSqrtC(y).squaredNorm();
    if (separable_)
      rank_mu.col(0) += w * y.cwiseAbs2();
    else
      rank_mu.noalias() += w * y * y.transpose();
  }
  if (separable_)
    c_.col(0) = keep * c_.col(0) + p_.c_1 * p_c_.cwiseAbs2() + p_.c_mu * rank_mu.col(0);
  else
    c_ = keep * c_ + p_.c_1 * p_c_ * p_c_.transpose() + p_.c_mu * rank_mu;
  if (!separable_) c_ = (0.5 * (c_ + c_.transpose())).eval();
  // step size: cumulative step-size adaptation
  sigma_ *= std::exp(p_.c_sigma / p_.d_sigma * (p_sigma_norm / p_.chi_n - 1));
  sigma_ = std::min(sigma_, kSigmaCapPerLimit * config_.gene_limit);
  // the next generation
  Decompose();
  Sample(generation + 1);
}

std::string Cmaes::State() const {
  StateWriter w;
  w.Value("sigma", sigma_);
  w.Values("mean", AsSpan(mean_));
  w.Values("p_sigma", AsSpan(p_sigma_));
  w.Values("p_c", AsSpan(p_c_));
  w.Values(separable_ ? "covariance_diagonal" : "covariance", AsSpan(c_));
  return w.Text();
}

void Cmaes::Restore(int generation, std::vector<Genome> population, const std::string& state,
                    const std::string& where) {
  // the distribution, as State() wrote it
  StateReader r(state, where);
  sigma_ = r.Value("sigma");
  if (sigma_ <= 0) r.Fail("sigma must be positive");
  const auto read = [&](const std::string& name, Eigen::VectorXd& v) {
    const std::vector<double> values = r.Values(name, n_);
    v = Eigen::Map<const Eigen::VectorXd>(values.data(), n_);
  };
  read("mean", mean_);
  read("p_sigma", p_sigma_);
  read("p_c", p_c_);
  const std::vector<double> c =
      r.Values(separable_ ? "covariance_diagonal" : "covariance", static_cast<size_t>(c_.size()));
  c_ = Eigen::Map<const Eigen::MatrixXd>(c.data(), c_.rows(), c_.cols());
  r.Finish();
  // the samples follow from it and the seed; they must be the population the checkpoint holds
  Decompose();
  Sample(generation);
  if (population != population_)
    throw InputError(where +
                     ": corrupt checkpoint: its population is not the one its CMA-ES "
                     "state samples in generation " +
                     std::to_string(generation));
}

}  // namespace swarmsense
