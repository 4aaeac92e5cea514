// What every scenario repeats, written once (issue 31.3). A task's scenario derives from
// ScenarioBase<Config, World, Episode> (or SingleSceneScenario, for a task with one compiled
// scene) and writes only what is its own: its genes' roles, terms, trial start, sensing,
// acting, result, view, trace and recorded state.
//
// The base holds the task's config (derived from CommonConfig: scenarios/common/common_config.h),
// its compiled world and its network layout, casts an Episode to the task's own, answers the
// overrides that read only those (name, setup, trial and genome length, inputs, numerical
// problems), and has the pieces of a control step every task has: the trial's reset
// (BeginTrial), a swarm robot's think-and-drive (ThinkAndDrive), the physics substeps
// (StepPhysics), and the common parts of the recorded state (CommonStateLayout, SetSectors,
// ResetState, AddCounters).
//
// Requirements on the types: Config has setup_name, steps, control_dt, ctrnn, wheel_noise and
// faults (CommonConfig); World has substeps; Episode has world_rng, noise_rng and faults, and
// inputs (robot-major, layout().inputs per robot); ThinkAndDrive also wants networks and wheels.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "scenarios/common/fault_inputs.h"
#include "scenarios/common/robot_outputs.h"
#include "src/control/ctrnn.h"
#include "src/core/rng.h"
#include "src/eval/scenario.h"
#include "src/faults/trial_faults.h"
#include "src/physics/diff_drive.h"
#include "src/physics/kinematic_speed_limit.h"
#include "src/physics/mujoco_runtime.h"
#include "src/sensors/sensor_mount.h"

namespace swarmsense {

template <typename ConfigT, typename WorldT, typename EpisodeT>
class ScenarioBase : public Scenario {
 public:
  std::string Name() const override { return name_; }
  std::string Setup() const override { return config_.setup_name; }
  // The network's genes; with heterogeneous swarms (config.profiles), every profile's.
  int GenomeLength() const override {
    if constexpr (requires(const ConfigT& c) { c.profiles; })
      return config_.profiles.GenomeLength(layout_.GenomeLength());
    else
      return layout_.GenomeLength();
  }
  int TrialSteps() const override { return config_.steps; }
  std::span<const double> Inputs(const Episode& episode) const override {
    return Cast(episode).inputs;
  }
  std::string Problem(const Episode& episode) const override {
    return SimulationProblem(PhysicsModel(episode), PhysicsState(episode));
  }

  const ConfigT& config() const { return config_; }
  const WorldT& world() const { return world_; }
  const CtrnnLayout& layout() const { return layout_; }

 protected:
  // The task `name` ("foraging") on `config`, its world built by `build` (in place: worlds
  // are never moved). The task's constructor then sets layout_ and input_kinds_.
  ScenarioBase(std::string name, const ConfigT& config, WorldT (*build)(const ConfigT&))
      : name_(std::move(name)), config_(config), world_(build(config)) {}

  // A swarm's network: one input per name (their sensor-fault kinds from the names:
  // fault_inputs.h), config.hidden hidden neurons and `outputs` outputs.
  void SetSwarmNetwork(const std::vector<std::string>& input_names, int outputs) {
    layout_.inputs = static_cast<int>(input_names.size());
    layout_.hidden = config_.hidden;
    layout_.outputs = outputs;
    input_kinds_ = InputKindsFromNames(input_names);
  }

  static EpisodeT& Cast(Episode& episode) { return static_cast<EpisodeT&>(episode); }
  static const EpisodeT& Cast(const Episode& episode) {
    return static_cast<const EpisodeT&>(episode);
  }

  // Starts a trial's bookkeeping: `d` reset on `m`, step 0, the trial's world and noise streams,
  // and its faults drawn for `robots` robots.
  void BeginTrial(EpisodeT& ep, const mjModel* m, mjData* d, const TrialId& trial,
                  int robots) const {
    mj_resetData(m, d);
    ep.step = 0;
    ep.world_rng = Rng(DeriveSeed(trial.seed, RngPurpose::kTrialWorld, {}));
    ep.noise_rng = Rng(DeriveSeed(trial.seed, RngPurpose::kTrialNoise, {}));
    ep.faults.Draw(config_.faults, trial.seed, robots, input_kinds_, config_.steps,
                   config_.control_dt);
  }

  // Robot r's row of the episode's inputs.
  std::span<double> RobotInputs(EpisodeT& ep, int r) const {
    return std::span<double>(ep.inputs.data() + r * layout_.inputs, layout_.inputs);
  }
  std::span<const double> RobotInputs(const EpisodeT& ep, int r) const {
    return std::span<const double>(ep.inputs.data() + r * layout_.inputs, layout_.inputs);
  }

  // Swarm robot r thinks (its network on its inputs, or its row of `outputs`: RobotOutputs)
  // and sets its wheels: ep.wheels[2r], [2r + 1] = (o - 0.5) * 2 * max_speed with the wheel
  // noise, then its wheel faults. Returns its outputs.
  std::span<const double> ThinkAndDrive(EpisodeT& ep, std::span<const double> outputs, int r,
                                        double max_speed) const {
    const std::span<const double> out =
        RobotOutputs(ep.networks[r], RobotInputs(std::as_const(ep), r), outputs, r);
    ep.wheels[2 * r] = WheelCommand(out[0], max_speed, config_.wheel_noise, ep.noise_rng);
    ep.wheels[2 * r + 1] = WheelCommand(out[1], max_speed, config_.wheel_noise, ep.noise_rng);
    ep.faults.ApplyWheels(r, ep.step, &ep.wheels[2 * r], &ep.wheels[2 * r + 1]);
    return out;
  }

  // The physics of one control step: world.substeps MuJoCo steps of `m`, `d`, each after
  // `before_step()` (wheels, kinematic walls) and followed by `limit` and `after_step()`.
  template <typename BeforeStep, typename AfterStep>
  void StepPhysics(const mjModel* m, mjData* d, const KinematicSpeedLimit& limit,
                   BeforeStep before_step, AfterStep after_step) const {
    for (int i = 0; i < world_.substeps; ++i) {
      before_step();
      mj_step(m, d);
      limit.Apply(m, d);
      after_step();
    }
  }
  template <typename BeforeStep>
  void StepPhysics(const mjModel* m, mjData* d, const KinematicSpeedLimit& limit,
                   BeforeStep before_step) const {
    StepPhysics(m, d, limit, before_step, [] {});
  }

  // The part of StateLayout every task fills alike: its inputs' and outputs' names, hidden
  // neurons, control step, and counters (the terms, then "fitness").
  TrialStateLayout CommonStateLayout(std::vector<std::string> input_names,
                                     std::vector<std::string> output_names) const {
    TrialStateLayout layout;
    layout.input_names = std::move(input_names);
    layout.output_names = std::move(output_names);
    layout.hidden = layout_.hidden;
    layout.control_dt = config_.control_dt;
    layout.counter_names = TermNames();
    layout.counter_names.push_back("fitness");
    return layout;
  }

  // The target sensors the viewer draws as sectors: `mounts`' axes, `range` (m) and `opening`
  // (rad).
  static void SetSectors(const std::vector<SensorMount>& mounts, double range, double opening,
                         TrialStateLayout* layout) {
    for (const SensorMount& mount : mounts) layout->sector_directions.push_back(mount.direction);
    layout->sector_range = range;
    layout->sector_opening = opening;
  }

  // A fresh recorded state at the episode's step.
  static void ResetState(const Episode& episode, TrialState* state) {
    *state = TrialState();
    state->step = episode.step;
  }

  // The recorded state's counters: the episode's terms so far, then its fitness.
  void AddCounters(const Episode& episode, TrialState* state) const {
    const TrialResult result = Result(episode);
    state->counters = result.terms;
    state->counters.push_back(result.fitness);
  }

  const std::string name_;
  ConfigT config_;
  WorldT world_;
  CtrnnLayout layout_;
  std::vector<InputKind> input_kinds_;  // of every input, for the sensor faults
};

// A task with one compiled scene: world.model (stepped), world.display_xml (drawn) and one
// episode.data (a DataPtr) for every condition.
template <typename ConfigT, typename WorldT, typename EpisodeT>
class SingleSceneScenario : public ScenarioBase<ConfigT, WorldT, EpisodeT> {
 public:
  std::unique_ptr<Episode> NewEpisode() const override {
    auto episode = std::make_unique<EpisodeT>();
    episode->data = MakeData(this->world_.model.get());
    return episode;
  }
  std::string SceneXml(int) const override { return this->world_.display_xml; }
  const mjModel* PhysicsModel(const Episode&) const override { return this->world_.model.get(); }
  const mjData* PhysicsState(const Episode& episode) const override {
    return this->Cast(episode).data.get();
  }

 protected:
  using ScenarioBase<ConfigT, WorldT, EpisodeT>::ScenarioBase;
};

}  // namespace swarmsense
