// The optimizers without a simulator: CMA-ES's default parameters against hand values, both
// CMA-ES variants and OpenAI-ES on a shifted sphere, mirrored sampling, centred ranks, and
// state that restores the exact continuation.
#include "src/evolution/optimizer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "src/core/input_error.h"
#include "src/evolution/checkpoint.h"
#include "src/evolution/cmaes.h"
#include "src/evolution/ga.h"
#include "src/evolution/map_elites.h"
#include "src/evolution/novelty_search.h"
#include "src/evolution/openai_es.h"

namespace swarmsense {
namespace {

using ::testing::HasSubstr;

// Fitness to maximise: -|x - 1|^2, best 0 at x = (1, ..., 1).
std::vector<double> ShiftedSphere(const std::vector<Genome>& population) {
  std::vector<double> fitness;
  for (const Genome& x : population) {
    double f = 0;
    for (double v : x) f -= (v - 1) * (v - 1);
    fitness.push_back(f);
  }
  return fitness;
}

// Runs `generations` generations of `optimizer` on the shifted sphere.
void RunOnSphere(Optimizer& optimizer, int generations, int first = 0) {
  for (int g = first; g < first + generations; ++g)
    optimizer.Tell(g, ShiftedSphere(optimizer.Population()), {});
}

double DistanceSquaredToOnes(const std::vector<double>& x) {
  double d = 0;
  for (double v : x) d += (v - 1) * (v - 1);
  return d;
}

TEST(CmaesDefaults, TutorialValuesForTenDimensions) {
  // n = 10: lambda = 4 + floor(3 ln 10) = 4 + floor(6.9078) = 10, mu = 5;
  // w'_i = ln(5.5) - ln i = 1.70475, 1.01160, 0.60614, 0.31845, 0.09531 (sum 3.73625)
  // -> w = 0.456273, 0.270753, 0.162231, 0.085234, 0.025510; mu_eff = 1 / sum w^2 = 3.16730
  const CmaesParameters p = CmaesDefaults(10, 0, false);
  EXPECT_EQ(p.lambda, 10);
  EXPECT_EQ(p.mu, 5);
  ASSERT_EQ(p.weights.size(), 10u);
  const double positive[] = {0.456273, 0.270753, 0.162231, 0.085234, 0.025510};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(p.weights[i], positive[i], 1e-6) << i;
  EXPECT_NEAR(p.mu_eff, 3.167299, 1e-6);
  // c_sigma = (mu_eff + 2) / (n + mu_eff + 5) = 5.16730 / 18.16730 = 0.284429
  EXPECT_NEAR(p.c_sigma, 0.284429, 1e-6);
  // d_sigma = 1 + 2 max(0, sqrt(2.1673 / 11) - 1) + c_sigma = 1 + 0 + 0.284429
  EXPECT_NEAR(p.d_sigma, 1.284429, 1e-6);
  // c_c = (4 + mu_eff / n) / (n + 4 + 2 mu_eff / n) = 4.316730 / 14.633460 = 0.294990
  EXPECT_NEAR(p.c_c, 0.294990, 1e-6);
  // c_1 = 2 / ((n + 1.3)^2 + mu_eff) = 2 / 130.8573 = 0.0152838
  EXPECT_NEAR(p.c_1, 0.0152838, 1e-7);
  // c_mu = 2 (mu_eff - 2 + 1 / mu_eff) / ((n + 2)^2 + mu_eff) = 2.966 / 147.167 = 0.0201543
  EXPECT_NEAR(p.c_mu, 0.0201543, 1e-7);
  // negative weights: w'_6..10 = -0.08701 .. -0.59784 (sum -1.79318), scaled to sum to
  // -min(1 + c_1 / c_mu = 1.75834, 1 + 2 mu_eff^- / (mu_eff + 2) = 2.54398,
  //      (1 - c_1 - c_mu) / (n c_mu) = 4.78589) = -1.75834
  double negative = 0;
  for (int i = 5; i < 10; ++i) {
    EXPECT_LT(p.weights[i], 0) << i;
    negative += p.weights[i];
  }
  EXPECT_NEAR(negative, -1.758341, 1e-6);
  EXPECT_NEAR(p.weights[9], -0.586222, 1e-6);
  // E|N(0, I)| = sqrt(10) (1 - 1/40 + 1/2100) = 3.084727
  EXPECT_NEAR(p.chi_n, 3.084727, 1e-6);
}

TEST(CmaesDefaults, SeparableRatesAndTheSwarmGenome) {
  // Ros & Hansen: c_1 and c_mu times (n + 2) / 3 = 4 at n = 10; positive weights only
  const CmaesParameters p = CmaesDefaults(10, 0, true);
  EXPECT_NEAR(p.c_1, 4 * 0.0152838, 4e-7);
  EXPECT_NEAR(p.c_mu, 4 * 0.0201543, 4e-7);
  for (int i = 5; i < 10; ++i) EXPECT_EQ(p.weights[i], 0) << i;
  // the 240- and 360-gene swarm genomes: 4 + floor(3 ln 240 = 16.44) = 20, 4 + floor(17.66) = 21
  EXPECT_EQ(CmaesDefaultPopulation(240), 20);
  EXPECT_EQ(CmaesDefaultPopulation(360), 21);
  // a given population is kept
  EXPECT_EQ(CmaesDefaults(360, 50, true).lambda, 50);
  EXPECT_EQ(CmaesDefaults(360, 50, true).mu, 25);
}

EvolutionConfig SphereConfig(const std::string& algorithm, int population) {
  EvolutionConfig c;
  c.algorithm = algorithm;
  c.population = population;
  c.initial_sd = 2;  // sigma_0
  c.gene_limit = 10;
  return c;
}

TEST(Cmaes, FullCovarianceConvergesOnTheShiftedSphere) {
  // n = 10, lambda 10, from m = 0 (|m - 1|^2 = 10) at sigma 2: CMA-ES gains about a factor
  // 10 in |m - 1|^2 every ~15 generations here; after 300 it is far below 1e-8
  Cmaes cma(SphereConfig("cmaes", 10), 10, 42, false);
  EXPECT_EQ(cma.Population().size(), 10u);
  RunOnSphere(cma, 300);
  const Eigen::VectorXd& m = cma.mean();
  EXPECT_LT(DistanceSquaredToOnes({m.data(), m.data() + m.size()}), 1e-8);
  EXPECT_LT(cma.sigma(), 1e-3);
}

TEST(Cmaes, SeparableConvergesOnTheShiftedSphere) {
  // n = 40, default lambda 4 + floor(3 ln 40) = 15; |m - 1|^2 starts at 40
  Cmaes sep(SphereConfig("sep_cmaes", 0), 40, 7, true);
  EXPECT_EQ(sep.Population().size(), 15u);
  RunOnSphere(sep, 600);
  const Eigen::VectorXd& m = sep.mean();
  EXPECT_LT(DistanceSquaredToOnes({m.data(), m.data() + m.size()}), 1e-6);
}

TEST(Cmaes, EvaluatedGenomesAreClampedSamplesAreNot) {
  // sigma_0 = 50 with genes limited to [-10, 10]: nearly every sample leaves the box
  EvolutionConfig c = SphereConfig("cmaes", 8);
  c.initial_sd = 50;
  Cmaes cma(c, 6, 3, false);
  bool outside = false;
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 6; ++j) {
      const double sampled = cma.mean()(j) + cma.sigma() * cma.steps()(j, k);
      const double evaluated = cma.Population()[k][j];
      EXPECT_LE(std::fabs(evaluated), 10.0);
      EXPECT_EQ(evaluated, std::clamp(sampled, -10.0, 10.0));
      outside = outside || std::fabs(sampled) > 10;
    }
  EXPECT_TRUE(outside);
}

// A copy of `a` restored from its population and state continues exactly like `a`.
void ExpectExactContinuation(Optimizer& a, Optimizer& b, int generation) {
  b.Restore(generation, a.Population(), a.State(), "test checkpoint");
  RunOnSphere(a, 3, generation);
  RunOnSphere(b, 3, generation);
  EXPECT_EQ(a.Population(), b.Population());
  EXPECT_EQ(a.State(), b.State());
}

TEST(OptimizerState, RestoredOptimizersContinueExactly) {
  for (const std::string algorithm : {"ga", "cmaes", "sep_cmaes", "openai_es"}) {
    SCOPED_TRACE(algorithm);
    const EvolutionConfig c = SphereConfig(algorithm, 12);
    const auto a = MakeOptimizer(c, 9, 11);
    RunOnSphere(*a, 4);
    const auto b = MakeOptimizer(c, 9, 11);
    ExpectExactContinuation(*a, *b, 4);
    // and not just any continuation: another seed differs
    const auto other = MakeOptimizer(c, 9, 12);
    RunOnSphere(*other, 7);
    EXPECT_NE(other->Population(), a->Population());
  }
}

TEST(OptimizerState, StateAndPopulationMustAgree) {
  const EvolutionConfig c = SphereConfig("cmaes", 6);
  Cmaes a(c, 5, 1, false);
  RunOnSphere(a, 2);
  Cmaes b(c, 5, 1, false);
  // a population that the state does not sample
  std::vector<Genome> edited = a.Population();
  edited[3][2] += 1e-9;
  try {
    b.Restore(2, edited, a.State(), "run/checkpoint.txt");
    FAIL() << "an edited population was accepted";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("run/checkpoint.txt: corrupt checkpoint"));
  }
  // a state with a field missing, a wrong count, a non-number
  std::string state = a.State();
  EXPECT_THROW(b.Restore(2, a.Population(), state.substr(0, state.find("\ncovariance")), "x"),
               InputError);
  std::string wrong = state;
  wrong.replace(wrong.find("mean 5"), 6, "mean 4");
  EXPECT_THROW(b.Restore(2, a.Population(), wrong, "x"), InputError);
  std::string nan = state;
  nan.replace(nan.find("sigma 1 ") + 8, 1, "nan");
  EXPECT_THROW(b.Restore(2, a.Population(), nan, "x"), InputError);
  // the GA keeps no state
  GeneticAlgorithm ga(SphereConfig("ga", 6), 5, 1);
  EXPECT_THROW(ga.Restore(0, ga.Population(), "sigma 1 1\n", "x"), InputError);
}

TEST(OpenAiEs, MirroredPairsSumToTwiceTheMean) {
  EvolutionConfig c = SphereConfig("openai_es", 8);
  c.openai_es.noise_sd = 0.5;
  OpenAiEs es(c, 7, 5);
  RunOnSphere(es, 2);
  ASSERT_EQ(es.Population().size(), 8u);
  for (int k = 0; k < 4; ++k) {
    const std::vector<double> plus = es.Perturbed(2 * k), minus = es.Perturbed(2 * k + 1);
    for (int j = 0; j < 7; ++j) {
      // (theta + s eps) + (theta - s eps) = 2 theta, to rounding
      EXPECT_NEAR(plus[j] + minus[j], 2 * es.theta()[j], 1e-12) << k << " " << j;
      EXPECT_NE(plus[j], minus[j]);
      // nothing here reaches the gene limit, so the evaluated genomes are the perturbations
      EXPECT_EQ(es.Population()[2 * k][j], plus[j]);
      EXPECT_EQ(es.Population()[2 * k + 1][j], minus[j]);
    }
  }
}

TEST(OpenAiEs, NegativeSecondMomentIsRefused) {
  // Adam divides by sqrt(v): a forged v of -1 would make theta NaN and every trial fail
  EvolutionConfig c = SphereConfig("openai_es", 8);
  OpenAiEs a(c, 3, 5);
  RunOnSphere(a, 2);
  const std::string state = a.State();
  const size_t line = state.find("second_moment ");
  ASSERT_NE(line, std::string::npos);
  const size_t first = state.find(' ', state.find(' ', line) + 1) + 1;  // after "second_moment 3"
  std::string forged = state;
  forged.replace(first, state.find(' ', first) - first, "-1");
  OpenAiEs b(c, 3, 5);
  try {
    b.Restore(2, a.Population(), forged, "run/checkpoint.txt");
    FAIL() << "a negative second moment was accepted:\n" << forged;
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("run/checkpoint.txt"));
    EXPECT_THAT(error.what(), HasSubstr("second_moment must be at least 0"));
  }
  EXPECT_NO_THROW(b.Restore(2, a.Population(), state, "run/checkpoint.txt"));
}

TEST(OpenAiEs, CentredRanksByHand) {
  // fitness 3, 1, 2, 2: best first 0, 2, 3 (ties: lower index higher), 1
  // -> r / (n - 1) - 0.5 with r = 3, 2, 1, 0
  const std::vector<double> ranks = CentredRanks(std::vector<double>{3, 1, 2, 2});
  ASSERT_EQ(ranks.size(), 4u);
  EXPECT_DOUBLE_EQ(ranks[0], 0.5);
  EXPECT_DOUBLE_EQ(ranks[1], -0.5);
  EXPECT_DOUBLE_EQ(ranks[2], 2.0 / 3 - 0.5);
  EXPECT_DOUBLE_EQ(ranks[3], 1.0 / 3 - 0.5);
}

TEST(OpenAiEs, ClimbsTheShiftedSphere) {
  // n = 10 from theta_0 ~ N(0, 4): Adam steps of about learning_rate 0.05 per gene and
  // generation reach the optimum (distance ~1 per gene) in a few dozen generations, then
  // hover within about noise_sd of it
  EvolutionConfig c = SphereConfig("openai_es", 40);
  c.openai_es.noise_sd = 0.05;
  c.openai_es.learning_rate = 0.05;
  c.openai_es.weight_decay = 0;
  OpenAiEs es(c, 10, 9);
  const double start = DistanceSquaredToOnes(es.theta());
  EXPECT_GT(start, 1.0);
  RunOnSphere(es, 400);
  EXPECT_LT(DistanceSquaredToOnes(es.theta()), 0.05);
}

TEST(CheckpointOptimizerState, WrittenAfterThePopulationAndReadBack) {
  Checkpoint c;
  c.population = {{0.5, -1}, {2, 3}};
  // the GA writes none: the checkpoint ends with the population
  const std::string ga = SerializeCheckpoint(c);
  EXPECT_EQ(ga.find("optimizer_state"), std::string::npos);
  EXPECT_EQ(ParseCheckpoint(ga, "ga.txt").optimizer_state, "");
  // other optimizers' lines come back verbatim
  c.optimizer_state = "sigma 1 0.5\nmean 2 0 1\n";
  const std::string text = SerializeCheckpoint(c);
  EXPECT_THAT(text, HasSubstr("population 2\n2 0.5 -1\n2 2 3\noptimizer_state 2\nsigma 1 0.5\n"));
  EXPECT_EQ(ParseCheckpoint(text, "c.txt").optimizer_state, c.optimizer_state);
}

// Experiment A's descriptor axes: mean range in [0, 3] m, mean opening in [0, 90] degrees.
const std::vector<DescriptorAxis> kRangeOpening = {{"mean_range", 0, 3},
                                                   {"mean_opening_deg", 0, 90}};

TEST(MapElites, CellOfAHandDescriptor) {
  const std::vector<int> grid = {10, 10};
  // 1.5 m is bin floor(1.5 / 3 * 10) = 5, 45 deg bin floor(45 / 90 * 10) = 5: 5 * 10 + 5
  EXPECT_EQ(GridCell({1.5, 45}, kRangeOpening, grid), 55);
  // 0.29 m: bin 0; 89.9 deg: bin 9 -> 9
  EXPECT_EQ(GridCell({0.29, 89.9}, kRangeOpening, grid), 9);
  // the interval's top end (3 m, 90 deg) and beyond fall in the last bins: 99
  EXPECT_EQ(GridCell({3.0, 90.0}, kRangeOpening, grid), 99);
  EXPECT_EQ(GridCell({7.0, -5.0}, kRangeOpening, grid), 90);
  // another grid: 4 x 3 cells, 2.2 m -> bin floor(2.93) = 2, 31 deg -> floor(1.03) = 1: 2 * 3 + 1
  EXPECT_EQ(GridCell({2.2, 31}, kRangeOpening, {4, 3}), 7);
}

TEST(MapElites, KeepsTheFittestPerCellAndBreedsFromTheArchive) {
  EvolutionConfig c = SphereConfig("map_elites", 4);
  MapElites me(c, 3, 1, kRangeOpening);
  // genomes 0 and 1 share cell 55 (1 is fitter), 2 is in cell 0, 3 ties 1 in cell 55
  me.Tell(0, std::vector<double>{1, 2, 0.5, 2},
          std::vector<Descriptor>{{1.5, 45}, {1.6, 46}, {0.1, 1}, {1.7, 47}});
  ASSERT_EQ(me.archive().size(), 2u);
  EXPECT_EQ(me.archive().at(55).fitness, 2);
  EXPECT_EQ(me.archive().at(55).descriptor, (Descriptor{1.6, 46}));  // a tie keeps the first
  EXPECT_EQ(me.archive().at(0).fitness, 0.5);
  EXPECT_EQ(me.ArchiveCsv(),
            "cell,mean_range_bin,mean_opening_deg_bin,fitness,mean_range,mean_opening_deg\n"
            "0,0,0,0.5,0.1,1\n"
            "55,5,5,2,1.6,46\n");
  // every child of generation 1 is a (mutated) copy of one of the two elites
  ASSERT_EQ(me.Population().size(), 4u);
  for (const Genome& child : me.Population()) EXPECT_EQ(child.size(), 3u);
  // the state restores the archive and with it the population
  MapElites again(c, 3, 1, kRangeOpening);
  again.Restore(1, me.Population(), me.State(), "x");
  EXPECT_EQ(again.ArchiveCsv(), me.ArchiveCsv());
  EXPECT_THROW(again.Restore(1, {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, me.State(), "x"),
               InputError);
}

TEST(Novelty, MeanDistanceToTheKNearest) {
  // points 0, 1, 3 on a line and an archive point at 10; from 0: distances 1, 3, 10
  const std::vector<Descriptor> points = {{0}, {1}, {3}};
  const std::vector<Descriptor> archive = {{10}};
  EXPECT_DOUBLE_EQ(NoveltyScore(0, points, archive, 1), 1.0);
  EXPECT_DOUBLE_EQ(NoveltyScore(0, points, archive, 2), 2.0);        // (1 + 3) / 2
  EXPECT_DOUBLE_EQ(NoveltyScore(0, points, archive, 15), 14.0 / 3);  // all three
  // from 3: distances 3, 2, 7 -> k = 2: 2.5; 2-D: (0,0) to (3,4) is 5
  EXPECT_DOUBLE_EQ(NoveltyScore(2, points, archive, 2), 2.5);
  EXPECT_DOUBLE_EQ(NoveltyScore(0, {{0, 0}, {3, 4}}, {}, 15), 5.0);
}

TEST(Novelty, ArchiveGrowsBySixAndTheStateRestoresIt) {
  EvolutionConfig c = SphereConfig("novelty", 10);
  c.elites = 2;
  NoveltySearch ns(c, 4, 3, kRangeOpening);
  std::vector<Descriptor> d;
  for (int i = 0; i < 10; ++i) d.push_back({0.3 * i, 9.0 * i});
  ns.Tell(0, std::vector<double>(10, 1.0), d);
  ns.Tell(1, std::vector<double>(10, 1.0), d);
  // archive_per_generation 6, stored scaled to [0, 1]: (0.3 i / 3, 9 i / 90) = (i / 10, i / 10)
  ASSERT_EQ(ns.archive().size(), 12u);
  for (const Descriptor& p : ns.archive()) EXPECT_NEAR(p[0], p[1], 1e-15);
  NoveltySearch again(c, 4, 3, kRangeOpening);
  again.Restore(2, ns.Population(), ns.State(), "x");
  EXPECT_EQ(again.archive(), ns.archive());
  EXPECT_THROW(again.Restore(3, ns.Population(), ns.State(), "x"), InputError);
}

}  // namespace
}  // namespace swarmsense
