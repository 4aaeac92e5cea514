#include "src/evolution/optimizer.h"

#include <stdexcept>

#include "src/evolution/cmaes.h"
#include "src/evolution/ga.h"
#include "src/evolution/map_elites.h"
#include "src/evolution/novelty_search.h"
#include "src/evolution/openai_es.h"

namespace swarmsense {

bool NeedsDescriptor(const std::string& algorithm) {
  return algorithm == "map_elites" || algorithm == "novelty";
}

std::unique_ptr<Optimizer> MakeOptimizer(const EvolutionConfig& config, int length, uint64_t seed,
                                         const std::vector<DescriptorAxis>& axes) {
  if (config.algorithm == "ga") return std::make_unique<GeneticAlgorithm>(config, length, seed);
  if (config.algorithm == "cmaes") return std::make_unique<Cmaes>(config, length, seed, false);
  if (config.algorithm == "sep_cmaes") return std::make_unique<Cmaes>(config, length, seed, true);
  if (config.algorithm == "openai_es") return std::make_unique<OpenAiEs>(config, length, seed);
  if (config.algorithm == "map_elites")
    return std::make_unique<MapElites>(config, length, seed, axes);
  if (config.algorithm == "novelty")
    return std::make_unique<NoveltySearch>(config, length, seed, axes);
  // the config reader allows only EvolutionAlgorithms()
  throw std::logic_error("no optimizer named '" + config.algorithm + "'");
}

}  // namespace swarmsense
