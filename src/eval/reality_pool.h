// Evolution across pseudo-realities (issue 30.4, `evolution.pseudo_realities`): a Scenario
// that runs each trial in one of K scenarios built beforehand (the task's config under K
// drawn pseudo-realities, src/run/experiment_config.cc), the one chosen by the trial's seed.
// So each sample of each generation meets its own draw from the pool, every genome of a
// generation meets the same draws (they share the sample seeds), and a seed always meets the
// same reality, whatever the thread count or the MPI rank (the choice reads the seed alone).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "src/eval/scenario.h"

namespace swarmsense {

class RealityPool : public Scenario {
 public:
  // `realities`: at least one, all the same task, setup and genome (InputError-free: the
  // caller builds them from one config).
  explicit RealityPool(std::vector<std::unique_ptr<Scenario>> realities);

  // The index of the reality a trial of seed `seed` runs in:
  // DeriveSeed(seed, kPseudoReality, {kPoolStream}) % K.
  int RealityOf(uint64_t seed) const;
  int Realities() const { return static_cast<int>(realities_.size()); }

  // What every reality shares: the first one's.
  std::string Name() const override { return first().Name(); }
  std::string Setup() const override { return first().Setup(); }
  int GenomeLength() const override { return first().GenomeLength(); }
  std::vector<std::string> GeneRoles() const override { return first().GeneRoles(); }
  int TrialSteps() const override { return first().TrialSteps(); }
  std::vector<std::string> TermNames() const override { return first().TermNames(); }
  double WorstFitness() const override { return first().WorstFitness(); }
  std::vector<DescriptorAxis> DescriptorAxes() const override { return first().DescriptorAxes(); }
  Descriptor TrialDescriptor(const TrialResult& result) const override {
    return first().TrialDescriptor(result);
  }
  int Conditions() const override { return first().Conditions(); }
  std::string ConditionName(int condition) const override {
    return first().ConditionName(condition);
  }
  int ShowcaseCondition() const override { return first().ShowcaseCondition(); }
  std::string SceneXml(int condition) const override { return first().SceneXml(condition); }
  std::vector<std::string> TraceColumns() const override { return first().TraceColumns(); }

  // A trial: Begin picks its reality; everything after runs in that reality's episode.
  std::unique_ptr<Episode> NewEpisode() const override;
  void Begin(Episode& episode, std::span<const double> genome, const TrialId& trial) const override;
  void Sense(Episode& episode) const override;
  void Act(Episode& episode, std::span<const double> outputs) const override;
  std::span<const double> Inputs(const Episode& episode) const override;
  std::string Problem(const Episode& episode) const override;
  TrialResult Result(const Episode& episode) const override;
  const mjModel* PhysicsModel(const Episode& episode) const override;
  const mjData* PhysicsState(const Episode& episode) const override;
  void View(const Episode& episode, SceneView* view) const override;
  void TraceRow(const Episode& episode, std::vector<double>* row) const override;
  TrialStateLayout StateLayout(const Episode& episode) const override;
  void State(const Episode& episode, TrialState* state) const override;

 private:
  const Scenario& first() const { return *realities_.front(); }
  // The reality the episode's trial runs in.
  const Scenario& Reality(const Episode& episode) const;
  std::vector<std::unique_ptr<Scenario>> realities_;
};

}  // namespace swarmsense
