#include "src/eval/reality_pool.h"

#include "src/core/rng.h"

namespace swarmsense {
namespace {

// The stream id of a trial's choice of reality (apart from a card's realities and bootstrap).
constexpr uint64_t kPoolStream = uint64_t{2} << 32;

// One episode per reality, made when a trial first needs it, and the one the trial runs in.
struct PoolEpisode : Episode {
  std::vector<std::unique_ptr<Episode>> episodes;
  int current = 0;
};

PoolEpisode& Pool(Episode& e) { return static_cast<PoolEpisode&>(e); }
const PoolEpisode& Pool(const Episode& e) { return static_cast<const PoolEpisode&>(e); }
Episode& Inner(Episode& e) { return *Pool(e).episodes[Pool(e).current]; }
const Episode& Inner(const Episode& e) { return *Pool(e).episodes[Pool(e).current]; }

}  // namespace

RealityPool::RealityPool(std::vector<std::unique_ptr<Scenario>> realities)
    : realities_(std::move(realities)) {}

const Scenario& RealityPool::Reality(const Episode& episode) const {
  return *realities_[Pool(episode).current];
}

int RealityPool::RealityOf(uint64_t seed) const {
  const uint64_t draw = DeriveSeed(seed, RngPurpose::kPseudoReality, {kPoolStream});
  return static_cast<int>(draw % realities_.size());
}

std::unique_ptr<Episode> RealityPool::NewEpisode() const {
  auto episode = std::make_unique<PoolEpisode>();
  episode->episodes.resize(realities_.size());
  return episode;
}

void RealityPool::Begin(Episode& episode, std::span<const double> genome,
                        const TrialId& trial) const {
  // the trial's reality, its episode made on first use
  PoolEpisode& pool = Pool(episode);
  pool.current = RealityOf(trial.seed);
  std::unique_ptr<Episode>& inner = pool.episodes[pool.current];
  if (!inner) inner = realities_[pool.current]->NewEpisode();
  realities_[pool.current]->Begin(*inner, genome, trial);
  pool.step = inner->step;
}

void RealityPool::Sense(Episode& episode) const { Reality(episode).Sense(Inner(episode)); }

void RealityPool::Act(Episode& episode, std::span<const double> outputs) const {
  Reality(episode).Act(Inner(episode), outputs);
  episode.step = Inner(episode).step;
}

std::span<const double> RealityPool::Inputs(const Episode& episode) const {
  return Reality(episode).Inputs(Inner(episode));
}

std::string RealityPool::Problem(const Episode& episode) const {
  return Reality(episode).Problem(Inner(episode));
}

TrialResult RealityPool::Result(const Episode& episode) const {
  return Reality(episode).Result(Inner(episode));
}

const mjModel* RealityPool::PhysicsModel(const Episode& episode) const {
  return Reality(episode).PhysicsModel(Inner(episode));
}

const mjData* RealityPool::PhysicsState(const Episode& episode) const {
  return Reality(episode).PhysicsState(Inner(episode));
}

void RealityPool::View(const Episode& episode, SceneView* view) const {
  Reality(episode).View(Inner(episode), view);
}

void RealityPool::TraceRow(const Episode& episode, std::vector<double>* row) const {
  Reality(episode).TraceRow(Inner(episode), row);
}

TrialStateLayout RealityPool::StateLayout(const Episode& episode) const {
  return Reality(episode).StateLayout(Inner(episode));
}

void RealityPool::State(const Episode& episode, TrialState* state) const {
  Reality(episode).State(Inner(episode), state);
}

}  // namespace swarmsense
