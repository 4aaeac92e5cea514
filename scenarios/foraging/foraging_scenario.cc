#include "scenarios/foraging/foraging_scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "scenarios/common/network_state.h"
#include "scenarios/common/robot_outputs.h"
#include "scenarios/common/thrust_view.h"
#include "scenarios/foraging/foraging_episode.h"
#include "src/sensors/cone_sensor.h"

namespace swarmsense {

namespace {

constexpr double kPreyMargin = 0.05;  // m, closest a prey centre comes to a wall's inner face

}  // namespace

ForagingScenario::ForagingScenario(const ForagingConfig& config)
    : SingleSceneScenario("foraging", config, BuildForagingWorld) {
  layout_.inputs =
      config.prey_sensors + config.wall_sensors + (config.scanner_on ? config.scanner.bins : 0);
  layout_.hidden = config.hidden;
  // outputs: wheels and actuator, the prey sensors' limits, the wall range, the scanner's view
  int next = config.setup == SensorSetup::kDynamic ? 5 : 3;
  if (config.wall_dynamic) wall_output_ = next++;
  if (config.scanner_on && config.scanner_dynamic) scan_output_ = next, next += 2;
  layout_.outputs = next;
  layout_.extra_genes = config.setup == SensorSetup::kGenome ? 2 : 0;
  input_kinds_.assign(layout_.inputs, InputKind::kProximity);  // prey and wall sensors
}

std::vector<std::string> ForagingScenario::GeneRoles() const {
  std::vector<std::string> inputs, extra;
  for (int k = 0; k < config_.prey_sensors; ++k) inputs.push_back("prey" + std::to_string(k));
  for (int k = 0; k < config_.wall_sensors; ++k) inputs.push_back("wall" + std::to_string(k));
  for (int k = 0; config_.scanner_on && k < config_.scanner.bins; ++k)
    inputs.push_back("scan" + std::to_string(k));
  if (config_.setup == SensorSetup::kGenome) extra = {"sensor opening gene", "sensor range gene"};
  return CtrnnGeneRoles(layout_, inputs, OutputNames(), extra);
}

std::vector<std::string> ForagingScenario::OutputNames() const {
  std::vector<std::string> outputs = {"left", "right", "actuator"};
  if (config_.setup == SensorSetup::kDynamic) outputs.insert(outputs.end(), {"range", "opening"});
  if (wall_output_ >= 0) outputs.push_back("wall_range");
  if (scan_output_ >= 0) outputs.insert(outputs.end(), {"scan_fov", "scan_turn"});
  return outputs;
}

std::vector<std::string> ForagingScenario::TermNames() const {
  std::vector<std::string> names = {"preys",           "bootstrap",  "collision_penalty",
                                    "collision_steps", "mean_range", "mean_opening_deg"};
  if (config_.wall_dynamic) names.push_back("mean_wall_range");
  if (config_.scanner_on) names.push_back("mean_scan_fov_deg");
  return names;
}

std::vector<DescriptorAxis> ForagingScenario::DescriptorAxes() const {
  return {{"mean_range", 0, config_.prey_range},
          {"mean_opening_deg", 0, config_.prey_opening * 180 / M_PI}};
}

Descriptor ForagingScenario::TrialDescriptor(const TrialResult& result) const {
  // a trial that failed before its result may lack its terms: the axes' low ends
  if (result.terms.size() < foraging_term::kCount) return {0, 0};
  return {result.terms[foraging_term::kMeanRange], result.terms[foraging_term::kMeanOpening]};
}

double ForagingScenario::WorstFitness() const {
  // below the lowest fitness a sound trial can reach: no prey, always far, always colliding
  const double diagonal = config_.arena_size * std::sqrt(2.0);
  const double far =
      std::max(0.0, (diagonal - config_.bootstrap_distance) / config_.bootstrap_distance);
  return -config_.steps * (config_.collision_penalty + config_.bootstrap_weight * far) - 1.0;
}

std::unique_ptr<Episode> ForagingScenario::NewEpisode() const {
  std::unique_ptr<Episode> episode = SingleSceneScenario::NewEpisode();
  Cast(*episode).preys.resize(config_.preys);
  Cast(*episode).inputs.resize(layout_.inputs);
  return episode;
}

// A uniform position inside the arena, not within consuming distance of the robot.
static Vec2 FreePosition(const ForagingConfig& c, Rng& rng, const Vec2& robot) {
  const double half = 0.5 * c.arena_size - kPreyMargin;
  Vec2 p;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    p = Vec2(rng.Uniform(-half, half), rng.Uniform(-half, half));
    if ((p - robot).norm() > c.consume_radius) break;
  }
  return p;
}

void ForagingScenario::Begin(Episode& episode, std::span<const double> genome,
                             const TrialId& trial) const {
  ForagingEpisode& ep = Cast(episode);
  const mjModel* m = world_.model.get();
  mjData* d = ep.data.get();
  // fresh state, streams, faults and controller
  BeginTrial(ep, m, d, trial, 1);
  ep.network = Ctrnn(layout_, config_.ctrnn, genome);
  // robot at the centre with a random heading, preys uniform
  world_.robot.SetPose(m, d, {0, 0, ep.world_rng.Uniform(-M_PI, M_PI)});
  for (int i = 0; i < config_.preys; ++i)
    ep.preys[i] = FreePosition(config_, ep.world_rng, Vec2::Zero());
  // sensor limits of the setup
  ep.range = config_.prey_range;
  ep.opening = config_.prey_opening;
  if (config_.setup == SensorSetup::kGenome) {
    const size_t n = genome.size();
    ep.range = (genome[n - 1] + 10) / 20 * config_.prey_range;
    ep.opening = (genome[n - 2] + 10) / 20 * config_.prey_opening;
  }
  ep.range_used = ep.range;
  ep.opening_used = ep.opening;
  ep.wall_range = ep.wall_range_used = config_.wall_range;
  ep.scan_fov = ep.scan_fov_used = config_.scanner_fov;
  ep.scan_turn = ep.scan_turn_used = 0;
  // accumulators
  ep.wheel_left = ep.wheel_right = 0;
  ep.actuator_active = false;
  ep.preys_consumed = ep.collision_steps = 0;
  ep.bootstrap = ep.range_sum = ep.opening_sum = ep.wall_range_sum = ep.scan_fov_sum = 0;
  mj_forward(m, d);
  ep.closest_prey = 0;
  ep.consumed = -1;
}

// Readings of every sensor at the robot's current pose (the input layout in the header).
static void ReadSensors(const ForagingConfig& c, const ForagingWorld& w, ForagingEpisode& ep,
                        const Pose2& pose) {
  const mjModel* m = w.model.get();
  const mjData* d = ep.data.get();
  Occlusion occlusion;
  if (c.prey_occlusion) occlusion = {m, d, w.wall_groups, w.sensor_height};
  ep.range_used = ep.range;
  ep.opening_used = ep.opening;
  ep.wall_range_used = ep.wall_range;
  ep.scan_fov_used = ep.scan_fov;
  ep.scan_turn_used = ep.scan_turn;
  // the rotation and the cone's half-angle once for all sensors
  const Rotation2 rotation(pose.heading);
  const double cos_half = std::cos(0.5 * ep.opening);
  for (size_t k = 0; k < w.prey_mounts.size(); ++k) {
    const SensorMount& mount = w.prey_mounts[k];
    const ConeQuery cone = MountedCone(pose, rotation, mount, ep.range, cos_half);
    ep.inputs[k] = ProximityReading(ClosestInCone(cone, ep.preys, occlusion), ep.range);
  }
  const size_t first_wall = w.prey_mounts.size();
  for (size_t k = 0; k < w.wall_mounts.size(); ++k)
    ep.inputs[first_wall + k] =
        ReadRaySensor(m, d, MountOrigin(pose, rotation, w.wall_mounts[k]), rotation.c, rotation.s,
                      w.sensor_height, w.wall_sensors[k], w.obstacles, ep.wall_range);
  if (c.scanner_on)
    w.scanner.Read(
        m, d, pose.position(), w.prey_z, pose.heading, ep.scan_fov, ep.scan_turn, ep.preys,
        w.prey_z, w.obstacles,
        std::span<double>(ep.inputs).subspan(first_wall + w.wall_mounts.size(), c.scanner.bins));
}

// Consumes the closest prey within reach of `robot`, replacing it; true if one was eaten.
static bool Consume(const ForagingConfig& c, ForagingEpisode& ep, const Vec2& robot) {
  int closest = -1;
  double best = c.consume_radius;
  for (int i = 0; i < c.preys; ++i) {
    const double d = (ep.preys[i] - robot).norm();
    if (d <= best) best = d, closest = i;
  }
  if (closest < 0) return false;
  ep.preys[closest] = FreePosition(c, ep.world_rng, robot);
  ep.consumed = closest;
  ++ep.preys_consumed;
  return true;
}

void ForagingScenario::Sense(Episode& episode) const {
  ForagingEpisode& ep = Cast(episode);
  ep.pose = world_.robot.GetPose(ep.data.get());
  ep.consumed = -1;
  ReadSensors(config_, world_, ep, ep.pose);
  ep.faults.ApplySensors(0, ep.step, ep.inputs);
}

void ForagingScenario::Act(Episode& episode, std::span<const double> outputs) const {
  ForagingEpisode& ep = Cast(episode);
  const mjModel* m = world_.model.get();
  mjData* d = ep.data.get();
  const Pose2& pose = ep.pose;
  // think, then act: wheels, prey actuator, sensor limits for the next step
  const std::span<const double> out = RobotOutputs(ep.network, ep.inputs, outputs, 0);
  ep.wheel_left = WheelCommand(out[0], config_.max_speed, config_.wheel_noise, ep.noise_rng);
  ep.wheel_right = WheelCommand(out[1], config_.max_speed, config_.wheel_noise, ep.noise_rng);
  ep.actuator_active = out[2] > 0.5;
  const bool consumed = ep.actuator_active && Consume(config_, ep, pose.position());
  if (config_.stop_while_picking && ep.actuator_active && !consumed)
    ep.wheel_left = ep.wheel_right = 0;
  ep.faults.ApplyWheels(0, ep.step, &ep.wheel_left, &ep.wheel_right);
  if (config_.setup == SensorSetup::kDynamic) {
    ep.range = out[3] * config_.prey_range;
    ep.opening = out[4] * config_.prey_opening;
  }
  if (wall_output_ >= 0) ep.wall_range = out[wall_output_] * config_.wall_range;
  if (scan_output_ >= 0) {
    ep.scan_fov = out[scan_output_] * config_.scanner_fov;
    ep.scan_turn = (out[scan_output_ + 1] - 0.5) * 2 * M_PI;
  }
  // simulate, noting any contact with a wall
  bool touched_wall = false, stopped = false;
  StepPhysics(
      m, d, world_.speed_limit,
      [&] {
        world_.robot.Drive(d, ep.wheel_left, ep.wheel_right);
        stopped = world_.walls.Clip(m, d);
      },
      [&] {
        touched_wall =
            touched_wall || stopped || TouchesGroup(m, d, world_.robot.base_body(), kWallGroup);
      });
  // score at the new position
  const Vec2 robot = world_.robot.GetPose(d).position();
  double closest2 = INFINITY;
  for (const Vec2& prey : ep.preys) closest2 = std::min(closest2, (prey - robot).squaredNorm());
  ep.closest_prey = std::sqrt(closest2);
  ep.bootstrap += (config_.bootstrap_distance - ep.closest_prey) / config_.bootstrap_distance *
                  config_.bootstrap_weight;
  ep.collision_steps += touched_wall ? 1 : 0;
  ep.range_sum += ep.range_used;
  ep.opening_sum += ep.opening_used;
  ep.wall_range_sum += ep.wall_range_used;
  ep.scan_fov_sum += ep.scan_fov_used;
  ++ep.step;
}

TrialResult ForagingScenario::Result(const Episode& episode) const {
  const ForagingEpisode& ep = Cast(episode);
  const double steps = std::max(1, ep.step);
  const double penalty = ep.collision_steps * config_.collision_penalty;
  TrialResult r;
  r.terms = {static_cast<double>(ep.preys_consumed),
             ep.bootstrap,
             penalty,
             static_cast<double>(ep.collision_steps),
             ep.range_sum / steps,
             ep.opening_sum / steps * 180 / M_PI};
  if (config_.wall_dynamic) r.terms.push_back(ep.wall_range_sum / steps);
  if (config_.scanner_on) r.terms.push_back(ep.scan_fov_sum / steps * 180 / M_PI);
  r.fitness = ep.preys_consumed + ep.bootstrap - penalty;
  return r;
}

void ForagingScenario::View(const Episode& episode, SceneView* view) const {
  const ForagingEpisode& ep = Cast(episode);
  const Pose2 pose = world_.robot.GetPose(ep.data.get());
  *view = SceneView();
  // the prey sensors with the limits of the last sensing, then the wall sensors
  for (const SensorMount& mount : world_.prey_mounts)
    view->sectors.push_back({MountOrigin(pose, mount), pose.heading + mount.direction,
                             ep.range_used, ep.opening_used, 0});
  for (const SensorMount& mount : world_.wall_mounts)
    view->sectors.push_back({MountOrigin(pose, mount), pose.heading + mount.direction,
                             ep.wall_range_used, config_.wall_opening, 1});
  if (config_.scanner_on)
    view->sectors.push_back({pose.position(), pose.heading + ep.scan_turn_used,
                             config_.scanner.range, ep.scan_fov_used, 0});
  // preys are the display scene's mocap bodies 0 .. preys-1; each prey sensor's pick is
  // highlighted (walls not occluding, as drawn), the closest of them as the target
  for (int i = 0; i < config_.preys; ++i) view->markers.push_back({i, ep.preys[i], true});
  const Rotation2 rotation(pose.heading);
  ConeHit target;
  for (const SensorMount& mount : world_.prey_mounts) {
    const ConeHit hit = ClosestInCone(
        MountedCone(pose, rotation, mount, ep.range_used, std::cos(0.5 * ep.opening_used)),
        ep.preys);
    if (hit.target < 0) continue;
    view->markers[hit.target].highlight = 1;
    if (target.target < 0 || hit.distance < target.distance) target = hit;
  }
  if (target.target >= 0) view->markers[target.target].highlight = 2;
  view->robots.push_back(pose.position());
  AddThrusts(world_.robot, ep.data.get(), view);
  const double half = 0.5 * config_.arena_size + config_.wall_thickness;
  view->frame_half_extent = Vec2(half, half);
  view->time = ep.step * config_.control_dt;
  view->fitness = Result(episode).fitness;
  char caption[128];
  // the task's count, then the limits of every sensor the robot has
  std::snprintf(caption, sizeof(caption), "preys %d", ep.preys_consumed);
  view->caption = caption;
  view->sector_names[0] = config_.scanner_on ? "prey sensors, scanner" : "prey sensors";
  if (config_.prey_sensors > 0) {
    std::snprintf(caption, sizeof(caption), "  range %.2f m  opening %.0f deg", ep.range_used,
                  ep.opening_used * 180 / M_PI);
    view->caption += caption;
  }
  if (config_.wall_dynamic) {
    std::snprintf(caption, sizeof(caption), "  wall range %.2f m", ep.wall_range_used);
    view->caption += caption;
  }
  if (config_.scanner_on) {
    std::snprintf(caption, sizeof(caption), "  scan %.0f deg, turned %.0f deg",
                  ep.scan_fov_used * 180 / M_PI, ep.scan_turn_used * 180 / M_PI);
    view->caption += caption;
  }
}

std::vector<std::string> ForagingScenario::TraceColumns() const {
  std::vector<std::string> columns = {"step",    "time",        "x",           "y",
                                      "heading", "wheel_left",  "wheel_right", "actuator",
                                      "range",   "opening_deg", "closest_prey"};
  for (int k = 0; k < config_.prey_sensors; ++k) columns.push_back("prey_" + std::to_string(k));
  for (int k = 0; k < config_.wall_sensors; ++k) columns.push_back("wall_" + std::to_string(k));
  for (int k = 0; config_.scanner_on && k < config_.scanner.bins; ++k)
    columns.push_back("scan_" + std::to_string(k));
  columns.insert(columns.end(), {"preys", "fitness"});
  return columns;
}

void ForagingScenario::TraceRow(const Episode& episode, std::vector<double>* row) const {
  const ForagingEpisode& ep = Cast(episode);
  const Pose2 pose = world_.robot.GetPose(ep.data.get());
  *row = {static_cast<double>(ep.step),
          ep.step * config_.control_dt,
          pose.x,
          pose.y,
          pose.heading,
          ep.wheel_left,
          ep.wheel_right,
          ep.actuator_active ? 1.0 : 0.0,
          ep.range_used,
          ep.opening_used * 180 / M_PI,
          ep.closest_prey};
  row->insert(row->end(), ep.inputs.begin(), ep.inputs.end());
  row->push_back(ep.preys_consumed);
  row->push_back(Result(episode).fitness);
}

TrialStateLayout ForagingScenario::StateLayout(const Episode&) const {
  // inputs as in the trace (prey_k, wall_k), outputs as in the header
  const std::vector<std::string> columns = TraceColumns();
  TrialStateLayout layout = CommonStateLayout(
      std::vector<std::string>(columns.begin() + 11, columns.begin() + 11 + layout_.inputs),
      OutputNames());
  layout.constants = {{"arena_size", config_.arena_size},
                      {"consume_radius", config_.consume_radius},
                      {"max_prey_range", config_.prey_range},
                      {"max_prey_opening", config_.prey_opening},
                      {"wall_range", config_.wall_range}};
  SetSectors(world_.prey_mounts, config_.prey_range, config_.prey_opening, &layout);
  return layout;
}

void ForagingScenario::State(const Episode& episode, TrialState* state) const {
  const ForagingEpisode& ep = Cast(episode);
  ResetState(episode, state);
  // the robot: pose, wheels, network, the limits its prey sensors sensed with
  state->robots.push_back(world_.robot.GetPose(ep.data.get()));
  state->wheels = {ep.wheel_left, ep.wheel_right};
  AddNetworkState(ep.inputs, ep.network, state);
  state->sensor_range = {ep.range_used};
  state->sensor_opening = {ep.opening_used};
  // preys, the one consumed this step marked
  for (int i = 0; i < config_.preys; ++i) {
    state->preys.push_back({ep.preys[i].x(), ep.preys[i].y(), 0});
    state->prey_state.push_back(i == ep.consumed ? 1 : 0);
  }
  AddCounters(episode, state);
}

}  // namespace swarmsense
