#include "src/evolution/ga.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace swarmsense {
namespace {

// Number of positions where two genomes of equal length hold different values.
int Differences(const Genome& a, const Genome& b) {
  int n = 0;
  for (size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
  return n;
}

TEST(GaInitialPopulation, SizeLengthAndLimits) {
  const EvolutionConfig config;  // population 100, initial_sd 2, gene_limit 10
  const std::vector<Genome> population = InitialPopulation(config, 59, 1234);
  ASSERT_EQ(population.size(), 100u);
  double sum = 0, squares = 0;
  int n = 0;
  for (const Genome& genome : population) {
    ASSERT_EQ(genome.size(), 59u);
    for (double gene : genome) {
      EXPECT_LE(std::fabs(gene), 10.0);
      sum += gene;
      squares += gene * gene;
      ++n;
    }
  }
  // genes ~ N(0, 1) * 2 over 5900 genes: mean within 0 +- 0.15 (~6 sigma),
  // sd within 2 +- 0.1 (~5 sigma)
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 0.15);
  EXPECT_NEAR(std::sqrt(squares / n - mean * mean), 2.0, 0.1);
  // genomes differ from each other
  EXPECT_NE(population[0], population[1]);
}

TEST(GaInitialPopulation, GenesAreClampedToTheLimit) {
  EvolutionConfig config;
  config.population = 10;
  config.initial_sd = 100.0;  // most draws land beyond +-10
  config.gene_limit = 10.0;
  int at_limit = 0;
  for (const Genome& genome : InitialPopulation(config, 50, 5)) {
    for (double gene : genome) {
      ASSERT_GE(gene, -10.0);
      ASSERT_LE(gene, 10.0);
      at_limit += std::fabs(gene) == 10.0;
    }
  }
  // P(|N(0,1)*100| > 10) = 0.92, so ~460 of 500 genes sit exactly at +-10
  EXPECT_GT(at_limit, 400);
}

TEST(GaInitialPopulation, DeterministicForASeedAndDifferentAcrossSeeds) {
  EvolutionConfig config;
  config.population = 20;
  EXPECT_EQ(InitialPopulation(config, 30, 77), InitialPopulation(config, 30, 77));
  const auto a = InitialPopulation(config, 30, 77);
  const auto b = InitialPopulation(config, 30, 78);
  for (int g = 0; g < 20; ++g) EXPECT_EQ(Differences(a[g], b[g]), 30) << "genome " << g;
}

TEST(GaInitialPopulation, GenomeDoesNotDependOnPopulationSize) {
  // one stream per genome: the first genomes are the same whatever the population size
  EvolutionConfig small, large;
  small.population = 3;
  large.population = 100;
  const auto a = InitialPopulation(small, 10, 9);
  const auto b = InitialPopulation(large, 10, 9);
  for (int g = 0; g < 3; ++g) EXPECT_EQ(a[g], b[g]);
}

TEST(GaRank, DescendingWithTiesByLowerIndex) {
  const std::vector<double> fitness = {1.0, 3.0, 2.0, 3.0, -1.0, 2.0};
  const std::vector<int> expected = {1, 3, 2, 5, 0, 4};
  EXPECT_EQ(RankByFitness(fitness), expected);
}

TEST(GaRank, AllEqualKeepsIndexOrder) {
  const std::vector<double> fitness(7, 0.5);
  EXPECT_EQ(RankByFitness(fitness), (std::vector<int>{0, 1, 2, 3, 4, 5, 6}));
  EXPECT_TRUE(RankByFitness(std::vector<double>{}).empty());
}

class GaNextGeneration : public ::testing::Test {
 protected:
  void SetUp() override {
    population_ = InitialPopulation(config_, kLength, 2024);
    // fitness[g] = (g * 37) % 100 is a permutation of 0..99: best is g with g*37 % 100 = 99,
    // i.e. g = 27 (27*37 = 999), then 98 -> g = 54 (1998), 97 -> g = 81 (2997),
    // 96 -> g = 8 (296), 95 -> g = 35 (1295)
    for (int g = 0; g < config_.population; ++g) fitness_.push_back((g * 37) % 100);
    ranking_ = RankByFitness(fitness_);
  }
  static constexpr int kLength = 100;
  EvolutionConfig config_;  // population 100, elites 5, rate 0.1, sd 1, limit 10
  std::vector<Genome> population_;
  std::vector<double> fitness_;
  std::vector<int> ranking_;
};

TEST_F(GaNextGeneration, RankingOfTheFixture) {
  EXPECT_EQ(std::vector<int>(ranking_.begin(), ranking_.begin() + 5),
            (std::vector<int>{27, 54, 81, 8, 35}));
}

TEST_F(GaNextGeneration, ElitesFirstAndUnchanged) {
  const std::vector<Genome> next = NextGeneration(population_, ranking_, config_, 99, 3);
  ASSERT_EQ(next.size(), 100u);
  const int elites[5] = {27, 54, 81, 8, 35};
  for (int e = 0; e < 5; ++e) EXPECT_EQ(next[e], population_[elites[e]]) << "elite " << e;
  for (const Genome& genome : next) EXPECT_EQ(genome.size(), static_cast<size_t>(kLength));
}

TEST_F(GaNextGeneration, ChildrenAreRoundRobinMutationsOfTheElites) {
  const std::vector<Genome> next = NextGeneration(population_, ranking_, config_, 99, 3);
  ASSERT_EQ(next.size(), 100u);
  int mutated = 0;
  int children_of[5] = {0, 0, 0, 0, 0};
  double diff_squares = 0;
  for (int c = 0; c < 95; ++c) {
    const Genome& child = next[5 + c];
    // child c's parent is elite c % 5: it agrees with that parent on the genes that were not
    // mutated (~90), and with no other elite anywhere (continuous genes never coincide)
    int parent = -1;
    for (int e = 0; e < 5; ++e) {
      const int same = kLength - Differences(child, next[e]);
      if (same > kLength / 2) {
        EXPECT_EQ(parent, -1) << "child " << c << " matches two elites";
        parent = e;
      } else {
        EXPECT_EQ(same, 0) << "child " << c << " shares genes with elite " << e;
      }
    }
    ASSERT_EQ(parent, c % 5) << "child " << c;
    ++children_of[parent];
    for (int i = 0; i < kLength; ++i) {
      if (child[i] == next[parent][i]) continue;
      ++mutated;
      diff_squares += (child[i] - next[parent][i]) * (child[i] - next[parent][i]);
      EXPECT_LE(std::fabs(child[i]), 10.0);
    }
  }
  for (int e = 0; e < 5; ++e) EXPECT_EQ(children_of[e], 19);
  // 95 * 100 = 9500 genes, P(mutation) = 0.1: 950 expected, sd ~29; accept 0.08 .. 0.12
  const double fraction = mutated / 9500.0;
  EXPECT_GT(fraction, 0.08);
  EXPECT_LT(fraction, 0.12);
  // the added noise is N(0, 1): its rms over ~950 genes is 1 +- ~0.03 (few clamped)
  EXPECT_NEAR(std::sqrt(diff_squares / mutated), 1.0, 0.12);
}

TEST_F(GaNextGeneration, DeterministicForSeedAndGeneration) {
  const auto a = NextGeneration(population_, ranking_, config_, 99, 3);
  const auto b = NextGeneration(population_, ranking_, config_, 99, 3);
  EXPECT_EQ(a, b);
  const auto other_generation = NextGeneration(population_, ranking_, config_, 99, 4);
  const auto other_seed = NextGeneration(population_, ranking_, config_, 100, 3);
  // elites equal, children differ
  for (int e = 0; e < 5; ++e) {
    EXPECT_EQ(a[e], other_generation[e]);
    EXPECT_EQ(a[e], other_seed[e]);
  }
  int differing_children_gen = 0, differing_children_seed = 0;
  for (int c = 5; c < 100; ++c) {
    differing_children_gen += a[c] != other_generation[c];
    differing_children_seed += a[c] != other_seed[c];
  }
  // another stream mutates other genes: two children of the same parent agree only when
  // neither stream mutated any of the 100 genes, P = 0.9^200 ~ 7e-10
  EXPECT_GE(differing_children_gen, 90);
  EXPECT_GE(differing_children_seed, 90);
}

TEST(GaMutation, ClampingAtTheGeneLimit) {
  EvolutionConfig config;
  config.population = 10;
  config.elites = 2;
  config.mutation_sd = 1000.0;  // every mutation jumps far past +-10
  const std::vector<Genome> population(10, Genome(100, 9.99));
  std::vector<int> ranking(10);
  for (int g = 0; g < 10; ++g) ranking[g] = g;
  const auto next = NextGeneration(population, ranking, config, 1, 0);
  ASSERT_EQ(next.size(), 10u);
  int at_limit = 0, mutated = 0;
  for (int c = 2; c < 10; ++c) {
    for (double gene : next[c]) {
      ASSERT_LE(gene, 10.0);
      ASSERT_GE(gene, -10.0);
      if (gene != 9.99) {
        ++mutated;
        // |9.99 + N(0, 1000)| <= 10 has probability ~0.016
        at_limit += gene == 10.0 || gene == -10.0;
      }
    }
  }
  EXPECT_GT(mutated, 40);  // 800 genes * 0.1
  EXPECT_GE(at_limit, mutated * 9 / 10);
}

TEST(GaMutation, RateZeroChangesNothingRateOneChangesEverything) {
  EvolutionConfig config;
  Genome genome(200, 0.5);
  config.mutation_rate = 0.0;
  EXPECT_EQ(Mutate(genome, config, 7), 0);
  EXPECT_EQ(genome, Genome(200, 0.5));
  config.mutation_rate = 1.0;
  EXPECT_EQ(Mutate(genome, config, 7), 200);
  EXPECT_EQ(Differences(genome, Genome(200, 0.5)), 200);
}

TEST(GaMutation, ReturnsTheNumberOfChangedGenesAndIsDeterministic) {
  EvolutionConfig config;  // rate 0.1
  const Genome original(1000, -3.0);
  Genome a = original, b = original;
  const int changed = Mutate(a, config, 42);
  EXPECT_EQ(Mutate(b, config, 42), changed);
  EXPECT_EQ(a, b);
  EXPECT_EQ(Differences(a, original), changed);
  // 1000 genes at 0.1: 100 +- 9.5
  EXPECT_GT(changed, 60);
  EXPECT_LT(changed, 140);
}

}  // namespace
}  // namespace swarmsense
