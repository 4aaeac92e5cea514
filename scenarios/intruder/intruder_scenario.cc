#include "scenarios/intruder/intruder_scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "scenarios/common/fault_inputs.h"
#include "scenarios/common/network_state.h"
#include "scenarios/common/robot_outputs.h"
#include "scenarios/common/start_layout.h"
#include "scenarios/common/swarm_spread.h"
#include "scenarios/common/thrust_view.h"
#include "scenarios/intruder/intruder_episode.h"
#include "src/sensors/cone_sensor.h"

namespace swarmsense {

namespace {

// A uniform waypoint in the area.
Vec2 RandomWaypoint(const IntruderConfig& c, Rng& rng) {
  const double half = 0.5 * c.area_size;
  return Vec2(rng.Uniform(-half, half), rng.Uniform(-half, half));
}

}  // namespace

IntruderScenario::IntruderScenario(const IntruderConfig& config)
    : SingleSceneScenario("intruder", config, BuildIntruderWorld) {
  SetSwarmNetwork(InputNames(), 2);
  // the drones fit in their start disc (InputError before any trial otherwise)
  Rng probe(0);
  SpreadStarts(world_.start, config.drones, config.start_spacing, probe, config.start_where);
}

std::vector<std::string> IntruderScenario::InputNames() const {
  std::vector<std::string> names;
  const auto add = [&names](const std::string& kind, int count) {
    for (int k = 0; k < count; ++k) names.push_back(kind + std::to_string(k));
  };
  add("intruder", 4);
  if (config_.sensing == IntruderSensing::kCollective) add("collective", 4);
  add("robot", 4);
  return names;
}

std::vector<std::string> IntruderScenario::GeneRoles() const {
  return CtrnnGeneRoles(layout_, InputNames(), {"left", "right"}, {});
}

std::vector<std::string> IntruderScenario::TermNames() const {
  return {"covered", "closeness", "first_detection_s", "dispersion"};
}

std::vector<DescriptorAxis> IntruderScenario::DescriptorAxes() const {
  // the waypoints' square bounds where the drones have reason to go; beyond is the last bin
  return {{"dispersion", 0, config_.area_size / std::sqrt(2.0)}, {"closeness", 0, 1}};
}

Descriptor IntruderScenario::TrialDescriptor(const TrialResult& result) const {
  // a trial that failed before its result may lack its terms: the axes' low ends
  if (result.terms.size() < intruder_term::kCount) return {0, 0};
  return {result.terms[intruder_term::kDispersion], result.terms[intruder_term::kCloseness]};
}

void IntruderScenario::SteerTowards(const Pose2& pose, const Vec2& waypoint, double cruise,
                                    double* left, double* right) {
  // turn in proportion to the heading error, fully at 45 deg or more
  const Vec2 to = waypoint - pose.position();
  const double error = WrapAngle(std::atan2(to.y(), to.x()) - pose.heading);
  const double turn = std::clamp(error / (M_PI / 4), -1.0, 1.0);
  *left = cruise * (1 - (kIntruderTurnSpeedUp - 1) * turn);
  *right = cruise * (1 + (kIntruderTurnSpeedUp - 1) * turn);
}

void IntruderScenario::Begin(Episode& episode, std::span<const double> genome,
                             const TrialId& trial) const {
  IntruderEpisode& ep = Cast(episode);
  const mjModel* m = world_.model.get();
  // fresh state, streams and faults; one network per drone
  BeginTrial(ep, m, ep.data.get(), trial, config_.drones);
  const int n = config_.drones;
  ep.networks.assign(n, Ctrnn(layout_, config_.ctrnn, genome));
  // drones spread in the start disc (start_layout.h), random headings
  const std::vector<Vec2> starts =
      SpreadStarts(world_.start, n, config_.start_spacing, ep.world_rng, config_.start_where);
  for (int r = 0; r < n; ++r)
    world_.drones[r].SetPose(m, ep.data.get(),
                             {starts[r].x(), starts[r].y(), ep.world_rng.Uniform(-M_PI, M_PI)});
  // the intruder at a random bearing and distance, heading anywhere, and its first waypoint
  const double distance =
      ep.world_rng.Uniform(config_.start_distance_min, config_.start_distance_max);
  const double bearing = ep.world_rng.Uniform(-M_PI, M_PI);
  world_.intruder.SetPose(m, ep.data.get(),
                          {distance * std::cos(bearing), distance * std::sin(bearing),
                           ep.world_rng.Uniform(-M_PI, M_PI)});
  ep.waypoint = RandomWaypoint(config_, ep.world_rng);
  // per-drone buffers and accumulators
  ep.channel.Reset(n, config_.comm_range);
  if (config_.faults.communication.Any())
    ep.channel.SetFaults(config_.faults.communication, ep.faults.ChannelSeed());
  ep.drone_grid = NeighborGrid(config_.robot_range);
  ep.inputs.assign(n * layout_.inputs, 0.0);
  ep.wheels.assign(2 * n, 0.0);
  ep.senses.assign(n, 0);
  ep.estimates.assign(n, {});
  ep.intruder_left = ep.intruder_right = 0;
  ep.covered_steps = 0;
  ep.closeness_sum = ep.dispersion_sum = 0;
  ep.first_covered_step = -1;
  mj_forward(m, ep.data.get());
}

// Poses of every drone and of the intruder now, and the drones' neighbour grid.
static void ReadPoses(const IntruderWorld& w, IntruderEpisode& ep) {
  ep.drones.clear();
  ep.drone_positions.clear();
  for (const DiffDrive& drone : w.drones) {
    ep.drones.push_back(drone.GetPose(ep.data.get()));
    ep.drone_positions.push_back(ep.drones.back().position());
  }
  ep.intruder = w.intruder.GetPose(ep.data.get());
  ep.drone_grid.Build(ep.drone_positions);
}

// Where drone r's own sighting and last step's messages put the intruder (world frame).
static void EstimateIntruder(IntruderEpisode& ep, int r) {
  const Pose2& me = ep.drones[r];
  const Rotation2 rotation(me.heading);
  ep.estimates[r].clear();
  if (ep.senses[r]) ep.estimates[r].push_back(ep.intruder.position());
  for (const Received<IntruderSighting>& m : ep.channel.Inbox(r)) {
    const Rotation2 sender(m.sender_heading);
    ep.estimates[r].push_back(me.position() +
                              rotation * (m.sender_position + sender * m.payload.relative));
  }
}

// Every input of drone r (layout in the header); whether it senses the intruder.
static void SenseDrone(const IntruderConfig& c, const IntruderWorld& w, IntruderEpisode& ep, int r,
                       int inputs) {
  const Pose2& pose = ep.drones[r];
  const Rotation2 rotation(pose.heading);
  double* in = ep.inputs.data() + r * inputs;
  int k = 0;
  // the intruder, onboard
  const Vec2 intruder[1] = {ep.intruder.position()};
  ep.senses[r] = 0;
  for (const SensorMount& mount : w.intruder_sensors) {
    in[k] = ProximityReading(
        ClosestInCone(MountedCone(pose, rotation, mount, c.intruder_range, w.cos_half_intruder),
                      intruder),
        c.intruder_range);
    // a sensor that reads something and works is a sighting (a failed one tells nothing);
    // every sensor has its own input
    if (in[k] > 0 && ep.faults.SensorWorking(r, ep.step, k)) ep.senses[r] = 1;
    ++k;
  }
  // the intruder as the neighbours saw it
  if (c.sensing == IntruderSensing::kCollective) {
    EstimateIntruder(ep, r);
    for (const SensorMount& mount : w.collective)
      in[k++] = ProximityReading(
          ClosestInCone(
              MountedCone(pose, rotation, mount, c.collective_range, w.cos_half_collective),
              ep.estimates[r]),
          c.collective_range);
  }
  // other drones nearby (neighbour grid, not all pairs)
  thread_local std::vector<int> near;
  thread_local std::vector<Vec2> others;
  ep.drone_grid.Neighbors(r, c.robot_range, &near);
  others.clear();
  for (int j : near) others.push_back(ep.drone_positions[j]);
  for (const SensorMount& mount : w.robot)
    in[k++] = ProximityReading(
        ClosestInCone(MountedCone(pose, rotation, mount, c.robot_range, w.cos_half_robot), others),
        c.robot_range);
}

// Coverage and closeness of this step (after physics).
static void Score(const IntruderConfig& c, const IntruderWorld& w, IntruderEpisode& ep) {
  const Vec2 intruder = w.intruder.GetPose(ep.data.get()).position();
  ep.drones_now.clear();
  for (const DiffDrive& drone : w.drones)
    ep.drones_now.push_back(drone.GetPose(ep.data.get()).position());
  double closest = INFINITY;
  for (const Vec2& drone : ep.drones_now) closest = std::min(closest, (drone - intruder).norm());
  if (closest <= c.intruder_range) {
    ++ep.covered_steps;
    if (ep.first_covered_step < 0) ep.first_covered_step = ep.step;
  }
  ep.closeness_sum += std::max(0.0, 1 - closest / c.closeness_range);
  ep.dispersion_sum += MeanDistanceToCentroid(ep.drones_now);
}

void IntruderScenario::Sense(Episode& episode) const {
  IntruderEpisode& ep = Cast(episode);
  const int n = config_.drones;
  // poses, then last step's messages arrive
  ReadPoses(world_, ep);
  for (int r = 0; r < n; ++r) ep.channel.SetMuted(r, ep.faults.Muted(r, ep.step));
  if (config_.sensing == IntruderSensing::kCollective) ep.channel.Deliver(ep.drones);
  // every drone senses (and broadcasts what it sensed)
  for (int r = 0; r < n; ++r) {
    SenseDrone(config_, world_, ep, r, layout_.inputs);
    ep.faults.ApplySensors(r, ep.step, RobotInputs(ep, r));
    if (config_.sensing == IntruderSensing::kCollective && ep.senses[r])
      ep.channel.Post(
          r, ep.drones[r],
          {Rotation2(-ep.drones[r].heading) * (ep.intruder.position() - ep.drone_positions[r])});
  }
}

void IntruderScenario::Act(Episode& episode, std::span<const double> outputs) const {
  IntruderEpisode& ep = Cast(episode);
  const mjModel* m = world_.model.get();
  mjData* d = ep.data.get();
  const int n = config_.drones;
  // every drone thinks and drives
  for (int r = 0; r < n; ++r) ThinkAndDrive(ep, outputs, r, config_.drone_speed);
  // the intruder heads for its waypoint, the next one once there
  if ((ep.waypoint - ep.intruder.position()).norm() <= config_.waypoint_radius)
    ep.waypoint = RandomWaypoint(config_, ep.world_rng);
  SteerTowards(ep.intruder, ep.waypoint, config_.intruder_speed, &ep.intruder_left,
               &ep.intruder_right);
  // physics, then the score of the new positions
  StepPhysics(m, d, world_.speed_limit, [&] {
    for (int r = 0; r < n; ++r) world_.drones[r].Drive(d, ep.wheels[2 * r], ep.wheels[2 * r + 1]);
    world_.intruder.Drive(d, ep.intruder_left, ep.intruder_right);
  });
  ++ep.step;
  Score(config_, world_, ep);
}

TrialResult IntruderScenario::Result(const Episode& episode) const {
  const IntruderEpisode& ep = Cast(episode);
  const double steps = std::max(1, ep.step);
  const double covered = ep.covered_steps / steps, closeness = ep.closeness_sum / steps;
  const int first = ep.first_covered_step < 0 ? ep.step : ep.first_covered_step;
  TrialResult r;
  r.terms = {covered, closeness, first * config_.control_dt, ep.dispersion_sum / steps};
  r.fitness = covered + config_.closeness_weight * closeness;
  return r;
}

void IntruderScenario::View(const Episode& episode, SceneView* view) const {
  const IntruderEpisode& ep = Cast(episode);
  const mjData* d = ep.data.get();
  *view = SceneView();
  // intruder sensors of every drone, thrusts, messages, estimates
  Vec2 lo = world_.intruder.GetPose(d).position(), hi = lo;
  for (const DiffDrive& drone : world_.drones) {
    const Pose2 pose = drone.GetPose(d);
    view->robots.push_back(pose.position());
    lo = lo.cwiseMin(pose.position());
    hi = hi.cwiseMax(pose.position());
    for (const SensorMount& mount : world_.intruder_sensors)
      view->sectors.push_back({MountOrigin(pose, mount), pose.heading + mount.direction,
                               config_.intruder_range, config_.intruder_opening, 0});
    AddThrusts(drone, d, view);
  }
  AddThrusts(world_.intruder, d, view);
  for (int r = 0; r < config_.drones && r < static_cast<int>(ep.estimates.size()); ++r) {
    for (const Received<IntruderSighting>& m : ep.channel.Inbox(r))
      view->links.push_back({ep.drone_positions.at(m.sender), ep.drone_positions.at(r)});
    for (const Vec2& estimate : ep.estimates[r]) view->estimates.push_back(estimate);
  }
  // the frame follows the swarm and the intruder
  view->target_name = "intruder";
  view->frame_center = 0.5 * (lo + hi);
  view->frame_half_extent = (0.5 * (hi - lo) + Vec2(5, 5)).cwiseMax(Vec2(12, 12));
  view->time = ep.step * config_.control_dt;
  view->fitness = Result(episode).fitness;
  char caption[128];
  std::snprintf(caption, sizeof(caption), "%s  %d drones  covered %.0f%%",
                config_.setup_name.c_str(), config_.drones,
                100 * Result(episode).terms[intruder_term::kCovered]);
  view->caption = caption;
  std::snprintf(caption, sizeof(caption), "intruder sensors %.3g m", config_.intruder_range);
  view->sector_names[0] = caption;
}

std::vector<std::string> IntruderScenario::TraceColumns() const {
  std::vector<std::string> columns = {"step",    "time",       "covered",
                                      "fitness", "intruder_x", "intruder_y"};
  // drone 0's pose, set-points and inputs
  for (const char* name : {"x0", "y0", "heading0", "left0", "right0"}) columns.push_back(name);
  for (const std::string& name : InputNames()) columns.push_back(name + "_0");
  return columns;
}

void IntruderScenario::TraceRow(const Episode& episode, std::vector<double>* row) const {
  const IntruderEpisode& ep = Cast(episode);
  const Pose2 pose = world_.drones[0].GetPose(ep.data.get());
  const Pose2 intruder = world_.intruder.GetPose(ep.data.get());
  const TrialResult result = Result(episode);
  *row = {static_cast<double>(ep.step),
          ep.step * config_.control_dt,
          result.terms[intruder_term::kCovered],
          result.fitness,
          intruder.x,
          intruder.y,
          pose.x,
          pose.y,
          pose.heading,
          ep.wheels[0],
          ep.wheels[1]};
  row->insert(row->end(), ep.inputs.begin(), ep.inputs.begin() + layout_.inputs);
}

TrialStateLayout IntruderScenario::StateLayout(const Episode&) const {
  TrialStateLayout layout = CommonStateLayout(InputNames(), {"left", "right"});
  layout.estimates = true;
  layout.robot_kind = "drone";
  layout.constants = {
      {"area_size", config_.area_size},
      {"intruder_range", config_.intruder_range},
      {"comm_range", config_.sensing == IntruderSensing::kCollective ? config_.comm_range : 0.0},
      {"waypoint_radius", config_.waypoint_radius}};
  SetSectors(world_.intruder_sensors, config_.intruder_range, config_.intruder_opening, &layout);
  return layout;
}

void IntruderScenario::State(const Episode& episode, TrialState* state) const {
  const IntruderEpisode& ep = Cast(episode);
  const bool collective = config_.sensing == IntruderSensing::kCollective;
  ResetState(episode, state);
  // drones: pose, set-points, network, broadcast, received, estimated
  state->wheels = ep.wheels;
  for (int r = 0; r < config_.drones; ++r) {
    state->robots.push_back(world_.drones[r].GetPose(ep.data.get()));
    AddNetworkState(RobotInputs(ep, r), ep.networks[r], state);
    state->posted.push_back(collective && ep.step > 0 && ep.senses[r] ? 1 : 0);
    for (const Received<IntruderSighting>& m : ep.channel.Inbox(r))
      state->messages.push_back({m.sender, r, m.distance});
    for (const Vec2& estimate : ep.estimates[r]) state->estimates.push_back({r, estimate});
  }
  // the intruder and where it heads
  state->has_intruder = true;
  state->intruder = world_.intruder.GetPose(ep.data.get());
  state->waypoint = ep.waypoint;
  AddCounters(episode, state);
}

}  // namespace swarmsense
