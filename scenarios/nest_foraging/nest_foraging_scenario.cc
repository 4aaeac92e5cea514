#include "scenarios/nest_foraging/nest_foraging_scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "scenarios/common/fault_inputs.h"
#include "scenarios/common/network_state.h"
#include "scenarios/common/robot_outputs.h"
#include "scenarios/common/start_layout.h"
#include "scenarios/common/thrust_view.h"
#include "scenarios/nest_foraging/nest_bootstrap.h"
#include "scenarios/nest_foraging/nest_foraging_episode.h"
#include "src/sensors/cone_sensor.h"

namespace swarmsense {

namespace {}  // namespace

NestForagingScenario::NestForagingScenario(const NestForagingConfig& config)
    : SingleSceneScenario("nest_foraging", config, BuildNestForagingWorld) {
  SetSwarmNetwork(InputNames(), 3);
  // the robots fit in their start area (InputError before any trial otherwise)
  Rng probe(0);
  SpreadStarts(world_.start, config.robots, world_.start_spacing, probe, config.start_where);
}

std::vector<std::string> NestForagingScenario::InputNames() const {
  std::vector<std::string> names;
  const auto add = [&names](const std::string& kind, int count, bool with_units) {
    for (int k = 0; k < count; ++k) {
      names.push_back(kind + std::to_string(k));
      if (with_units) names.push_back(kind + std::to_string(k) + "_units");
    }
  };
  if (config_.sensing == ResourceSensing::kIdeal) {
    add("resource", 4, true);
  } else {
    names.insert(names.end(),
                 {"onboard_left", "onboard_left_units", "onboard_right", "onboard_right_units"});
    add("virtual", 4, true);
  }
  add("robot", 4, false);
  add("nest", 4, false);
  names.push_back("carrying");
  return names;
}

std::vector<std::string> NestForagingScenario::GeneRoles() const {
  return config_.profiles.GeneRoles(
      CtrnnGeneRoles(layout_, InputNames(), {"left", "right", "gripper"}, {}));
}

std::vector<std::string> NestForagingScenario::TermNames() const {
  return {"foraged",           "bootstrap_cluster", "bootstrap_nest",
          "clusters_depleted", "nest_distance",     "carrying"};
}

std::vector<DescriptorAxis> NestForagingScenario::DescriptorAxes() const {
  // clusters appear at most half the area's diagonal from the nest; beyond is the last bin
  return {{"nest_distance", 0, config_.area / std::sqrt(2.0)}, {"carrying", 0, 1}};
}

Descriptor NestForagingScenario::TrialDescriptor(const TrialResult& result) const {
  // a trial that failed before its result may lack its terms: the axes' low ends
  if (result.terms.size() < nest_foraging_term::kCount) return {0, 0};
  return {result.terms[nest_foraging_term::kNestDistance],
          result.terms[nest_foraging_term::kCarrying]};
}

double NestForagingScenario::WorstFitness() const {
  // below any sound trial: with the bootstrap clamped at 0 no trial scores below 0; as written,
  // B >= -(D - S) / S per robot and step, and no distance D to the nest or a cluster exceeds
  // the square's half-diagonal plus the farthest a robot can drive
  if (!config_.literal_bootstrap) return -1.0;
  const double reach = config_.steps * config_.control_dt * config_.max_speed;
  const double far = (std::sqrt(0.5) * config_.area + config_.nest_radius + reach) / config_.area;
  return -config_.steps * config_.robots * std::max(config_.cluster_weight, config_.nest_weight) *
             far -
         1.0;
}

// A new cluster uniform in the square, clear of the nest, with min..max units.
static ResourceCluster NewCluster(const NestForagingConfig& c, Rng& rng, int id) {
  ResourceCluster cluster;
  cluster.id = id;
  const double half = 0.5 * c.area;
  do cluster.position = Vec2(rng.Uniform(-half, half), rng.Uniform(-half, half));
  while (cluster.position.norm() < c.nest_radius + c.cluster_radius);
  cluster.units = c.min_units + static_cast<int>(rng.Below(c.max_units - c.min_units + 1));
  return cluster;
}

void NestForagingScenario::Begin(Episode& episode, std::span<const double> genome,
                                 const TrialId& trial) const {
  NestForagingEpisode& ep = Cast(episode);
  const mjModel* m = world_.model.get();
  // fresh state, streams and faults; the networks of the robots' profiles
  BeginTrial(ep, m, ep.data.get(), trial, config_.robots);
  const int n = config_.robots;
  ep.profile = config_.profiles.Assign(n);
  ep.networks.clear();
  for (int r = 0; r < n; ++r)
    ep.networks.emplace_back(layout_, config_.ctrnn,
                             config_.profiles.NetworkGenes(genome, ep.profile[r]));
  // robots spread in the nest (start_layout.h), random headings; then the cluster
  const std::vector<Vec2> starts =
      SpreadStarts(world_.start, n, world_.start_spacing, ep.world_rng, config_.start_where);
  for (int r = 0; r < n; ++r)
    world_.robots[r].SetPose(m, ep.data.get(),
                             {starts[r].x(), starts[r].y(), ep.world_rng.Uniform(-M_PI, M_PI)});
  ep.cluster = NewCluster(config_, ep.world_rng, 0);
  // buffers and accumulators
  ep.robot_grid = NeighborGrid(config_.robot_range);
  ep.channel.Reset(n, config_.comm_range);
  if (config_.faults.communication.Any())
    ep.channel.SetFaults(config_.faults.communication, ep.faults.ChannelSeed());
  ep.memories.assign(n, ObservationMemory());
  ep.carrying.assign(n, 0);
  ep.inputs.assign(n * layout_.inputs, 0.0);
  ep.wheels.assign(2 * n, 0.0);
  ep.gripper.assign(n, 0);
  ep.foraged = ep.clusters_depleted = 0;
  ep.bootstrap_cluster = ep.bootstrap_nest = 0;
  ep.nest_distance_sum = ep.carrying_sum = 0;
  mj_forward(m, ep.data.get());
}

// Proximity and units of the closest of `targets` in a cone (units from `units_of`).
template <typename UnitsOf>
static void ReadResourceCone(const ConeQuery& cone, std::span<const Vec2> targets,
                             double units_scale, UnitsOf units_of, double* out) {
  const ConeHit hit = ClosestInCone(cone, targets);
  out[0] = ProximityReading(hit, cone.range);
  out[1] = hit.target < 0 ? 0.0 : std::min(1.0, units_of(hit.target) / units_scale);
}

// Every input of robot r (layout in the header); remembers the cluster when it sees it.
static void SenseRobot(const NestForagingConfig& c, const NestForagingWorld& w,
                       NestForagingEpisode& ep, int r, int inputs) {
  const Pose2& pose = ep.poses[r];
  const Rotation2 rotation(pose.heading);
  double* in = ep.inputs.data() + r * inputs;
  int k = 0;
  const Vec2 cluster[] = {ep.cluster.position};
  const auto cluster_units = [&ep](int) { return static_cast<double>(ep.cluster.units); };
  // the robot's profile: the range and opening of its resource sensors
  const SensorProfile& own = c.profiles.profiles[ep.profile[r]];
  const double cos_half = w.cos_half_profile[ep.profile[r]];
  if (c.sensing == ResourceSensing::kIdeal) {
    // the cluster itself, all around, 120 m
    for (const SensorMount& mount : w.ideal) {
      ReadResourceCone(MountedCone(pose, rotation, mount, own.range, cos_half), cluster,
                       c.units_scale, cluster_units, in + k);
      k += 2;
    }
  } else {
    // onboard: the cluster within 5 m, remembered when seen
    bool seen = false;
    for (const SensorMount& mount : w.onboard) {
      ReadResourceCone(MountedCone(pose, rotation, mount, own.range, cos_half), cluster,
                       c.units_scale, cluster_units, in + k);
      seen = seen || (in[k] > 0 &&
                      ep.faults.SensorWorking(r, ep.step, k));  // a failed sensor remembers nothing
      k += 2;
    }
    const double now = ep.step * c.control_dt;
    if (seen) ep.memories[r].Remember({ep.cluster.id, now, ep.cluster.units, ep.cluster.position});
    // virtual: the closest remembered cluster in each cone
    thread_local std::vector<Vec2> remembered;
    remembered.clear();
    const std::span<const Observation> entries = ep.memories[r].entries();
    for (const Observation& e : entries) remembered.push_back(e.position);
    const auto remembered_units = [&entries](int i) {
      return static_cast<double>(entries[i].units);
    };
    for (const SensorMount& mount : w.virtual_sensors) {
      ReadResourceCone(MountedCone(pose, rotation, mount, c.virtual_range, w.cos_half_virtual),
                       remembered, c.units_scale, remembered_units, in + k);
      k += 2;
    }
  }
  // other robots nearby (neighbour grid), the nest, the gripper's load
  thread_local std::vector<int> near;
  thread_local std::vector<Vec2> others;
  ep.robot_grid.Neighbors(r, c.robot_range, &near);
  others.clear();
  for (int j : near) others.push_back(ep.positions[j]);
  for (const SensorMount& mount : w.robot)
    in[k++] = ProximityReading(
        ClosestInCone(MountedCone(pose, rotation, mount, c.robot_range, w.cos_half_robot), others),
        c.robot_range);
  const Vec2 nest[] = {Vec2::Zero()};
  for (const SensorMount& mount : w.nest)
    in[k++] = ProximityReading(
        ClosestInCone(MountedCone(pose, rotation, mount, c.nest_range, w.cos_half_nest), nest),
        c.nest_range);
  in[k++] = ep.carrying[r] ? 1.0 : 0.0;
}

// Deposits in the nest, then picks from the cluster, robot by robot in index order.
static void DepositAndPick(const NestForagingConfig& c, NestForagingEpisode& ep,
                           const std::vector<Vec2>& positions) {
  for (size_t r = 0; r < positions.size(); ++r) {
    if (ep.carrying[r] && positions[r].norm() <= c.nest_radius) {
      ep.carrying[r] = 0;
      ++ep.foraged;
    }
    if (!ep.gripper[r] || ep.carrying[r] ||
        (positions[r] - ep.cluster.position).norm() > c.cluster_radius)
      continue;
    ep.carrying[r] = 1;
    // the last unit removes the cluster; a new one appears at random
    if (--ep.cluster.units == 0) {
      ++ep.clusters_depleted;
      ep.cluster = NewCluster(c, ep.world_rng, ep.cluster.id + 1);
    }
  }
}

void NestForagingScenario::Sense(Episode& episode) const {
  NestForagingEpisode& ep = Cast(episode);
  const mjData* d = ep.data.get();
  const int n = config_.robots;
  const double now = ep.step * config_.control_dt;
  // poses; last step's memories arrive; old entries expire
  ep.poses.clear();
  ep.positions.clear();
  for (const DiffDrive& robot : world_.robots) {
    ep.poses.push_back(robot.GetPose(d));
    ep.positions.push_back(ep.poses.back().position());
  }
  ep.robot_grid.Build(ep.positions);
  const bool sharing = config_.sensing == ResourceSensing::kCollective;
  for (int r = 0; r < n; ++r) ep.channel.SetMuted(r, ep.faults.Muted(r, ep.step));
  if (sharing) ep.channel.Deliver(ep.poses);
  for (int r = 0; r < n; ++r) {
    if (sharing)
      for (const Received<std::vector<Observation>>& message : ep.channel.Inbox(r))
        ep.memories[r].Merge(message.payload);
    ep.memories[r].Expire(now, config_.seconds_per_unit);
  }
  // sense, broadcast
  for (int r = 0; r < n; ++r) {
    SenseRobot(config_, world_, ep, r, layout_.inputs);
    ep.faults.ApplySensors(r, ep.step, RobotInputs(ep, r));
    if (sharing && !ep.memories[r].entries().empty())
      ep.channel.Post(r, ep.poses[r],
                      std::vector<Observation>(ep.memories[r].entries().begin(),
                                               ep.memories[r].entries().end()));
  }
}

void NestForagingScenario::Act(Episode& episode, std::span<const double> outputs) const {
  NestForagingEpisode& ep = Cast(episode);
  const mjModel* m = world_.model.get();
  mjData* d = ep.data.get();
  const int n = config_.robots;
  // think, then grip and drive
  for (int r = 0; r < n; ++r)
    ep.gripper[r] = ThinkAndDrive(ep, outputs, r, config_.max_speed)[2] > 0.5;
  // physics
  StepPhysics(m, d, world_.speed_limit, [&] {
    for (int r = 0; r < n; ++r) world_.robots[r].Drive(d, ep.wheels[2 * r], ep.wheels[2 * r + 1]);
  });
  // the task at the new positions, then the bootstrap terms
  thread_local std::vector<Vec2> positions;  // no allocation per step
  positions.clear();
  for (const DiffDrive& robot : world_.robots) positions.push_back(robot.GetPose(d).position());
  DepositAndPick(config_, ep, positions);
  for (int r = 0; r < n; ++r) {
    ep.nest_distance_sum += positions[r].norm();
    ep.carrying_sum += ep.carrying[r] ? 1 : 0;
    if (ep.carrying[r])
      ep.bootstrap_nest += BootstrapTerm(positions[r].norm(), config_.area, config_.nest_weight,
                                         config_.literal_bootstrap);
    else
      ep.bootstrap_cluster +=
          BootstrapTerm((positions[r] - ep.cluster.position).norm(), config_.area,
                        config_.cluster_weight, config_.literal_bootstrap);
  }
  ++ep.step;
}

TrialResult NestForagingScenario::Result(const Episode& episode) const {
  const NestForagingEpisode& ep = Cast(episode);
  TrialResult r;
  const double robot_steps = std::max(ep.step, 1) * static_cast<double>(config_.robots);
  r.terms = {static_cast<double>(ep.foraged),
             ep.bootstrap_cluster,
             ep.bootstrap_nest,
             static_cast<double>(ep.clusters_depleted),
             ep.nest_distance_sum / robot_steps,
             ep.carrying_sum / robot_steps};
  r.fitness = ep.foraged + ep.bootstrap_cluster + ep.bootstrap_nest;
  return r;
}

namespace {

// One label per remembered place: how many robots remember it, and the age of their memories
// ("memory: 3 robots, 12-40 s old").
void AddMemoryLabels(const NestForagingEpisode& ep, double now, SceneView* view) {
  struct Place {
    Vec2 position;
    int robots = 0;
    double youngest = INFINITY, oldest = 0;
  };
  std::vector<Place> places;
  for (const ObservationMemory& memory : ep.memories)
    for (const Observation& entry : memory.entries()) {
      auto place = std::find_if(places.begin(), places.end(), [&](const Place& p) {
        return (p.position - entry.position).norm() < 1e-9;
      });
      if (place == places.end()) place = places.insert(places.end(), Place{entry.position});
      place->robots += 1;
      place->youngest = std::min(place->youngest, now - entry.time);
      place->oldest = std::max(place->oldest, now - entry.time);
    }
  for (const Place& p : places) {
    char text[96];
    std::snprintf(text, sizeof(text), "memory: %d robot%s, %.0f-%.0f s old", p.robots,
                  p.robots == 1 ? "" : "s", p.youngest, p.oldest);
    view->labels.push_back({p.position, text});
  }
}

}  // namespace

void NestForagingScenario::View(const Episode& episode, SceneView* view) const {
  const NestForagingEpisode& ep = Cast(episode);
  *view = SceneView();
  // robots, their onboard sensors, what they carry and remember
  Vec2 lo = ep.cluster.position.cwiseMin(Vec2::Zero()),
       hi = ep.cluster.position.cwiseMax(Vec2::Zero());
  for (int r = 0; r < config_.robots; ++r) {
    const Pose2 pose = world_.robots[r].GetPose(ep.data.get());
    view->robots.push_back(pose.position());
    AddThrusts(world_.robots[r], ep.data.get(), view);
    lo = lo.cwiseMin(pose.position());
    hi = hi.cwiseMax(pose.position());
    const SensorProfile& own = config_.profiles.profiles[config_.profiles.Of(r, config_.robots)];
    for (const SensorMount& mount : world_.onboard)
      view->sectors.push_back(
          {MountOrigin(pose, mount), pose.heading + mount.direction, own.range, own.opening, 0});
    if (r < static_cast<int>(ep.carrying.size()) && ep.carrying[r]) view->carrying.push_back(r);
    if (r < static_cast<int>(ep.memories.size()))
      for (const Observation& e : ep.memories[r].entries()) view->estimates.push_back(e.position);
    if (r < static_cast<int>(ep.positions.size()))
      for (const Received<std::vector<Observation>>& m : ep.channel.Inbox(r))
        view->links.push_back({ep.positions.at(m.sender), ep.positions.at(r)});
  }
  // the nest (mocap 0) and the cluster (mocap 1), labelled; the frame follows swarm, nest and
  // cluster
  view->markers.push_back({0, Vec2::Zero(), true});
  view->markers.push_back({1, ep.cluster.position, true});
  view->target_name = "";
  view->labels.push_back({Vec2::Zero(), "nest"});
  view->labels.push_back(
      {ep.cluster.position, "cluster: " + std::to_string(ep.cluster.units) + " units"});
  AddMemoryLabels(ep, ep.step * config_.control_dt, view);
  view->frame_center = 0.5 * (lo + hi);
  view->frame_half_extent = (0.5 * (hi - lo) + Vec2(5, 5)).cwiseMax(Vec2(10, 10));
  view->time = ep.step * config_.control_dt;
  view->fitness = Result(episode).fitness;
  char caption[128];
  std::snprintf(caption, sizeof(caption), "%s  foraged %d  cluster %d units",
                config_.setup_name.c_str(), ep.foraged, ep.cluster.units);
  view->caption = caption;
  view->sector_names[0] = "resource sensors " + config_.profiles.RangesText();
}

std::vector<std::string> NestForagingScenario::TraceColumns() const {
  std::vector<std::string> columns = {"step",      "time",      "foraged",       "fitness",
                                      "cluster_x", "cluster_y", "cluster_units", "x0",
                                      "y0",        "heading0",  "carrying0",     "memory0"};
  for (const std::string& name : InputNames()) columns.push_back(name + "_0");
  return columns;
}

void NestForagingScenario::TraceRow(const Episode& episode, std::vector<double>* row) const {
  const NestForagingEpisode& ep = Cast(episode);
  const Pose2 pose = world_.robots[0].GetPose(ep.data.get());
  *row = {static_cast<double>(ep.step),
          ep.step * config_.control_dt,
          static_cast<double>(ep.foraged),
          Result(episode).fitness,
          ep.cluster.position.x(),
          ep.cluster.position.y(),
          static_cast<double>(ep.cluster.units),
          pose.x,
          pose.y,
          pose.heading,
          static_cast<double>(ep.carrying[0]),
          static_cast<double>(ep.memories[0].entries().size())};
  row->insert(row->end(), ep.inputs.begin(), ep.inputs.begin() + layout_.inputs);
}

TrialStateLayout NestForagingScenario::StateLayout(const Episode&) const {
  TrialStateLayout layout = CommonStateLayout(InputNames(), {"left", "right", "gripper"});
  layout.memories = true;
  layout.constants = {
      {"nest_x", 0.0},
      {"nest_y", 0.0},
      {"nest_radius", config_.nest_radius},
      {"cluster_radius", config_.cluster_radius},
      {"area", config_.area},
      {"comm_range", config_.sensing == ResourceSensing::kCollective ? config_.comm_range : 0.0},
      {"seconds_per_unit", config_.seconds_per_unit}};
  SetSectors(world_.onboard, config_.onboard_range, config_.onboard_opening, &layout);
  return layout;
}

void NestForagingScenario::State(const Episode& episode, TrialState* state) const {
  const NestForagingEpisode& ep = Cast(episode);
  const bool sharing = config_.sensing == ResourceSensing::kCollective;
  ResetState(episode, state);
  // robots: pose, wheels, network, load, memory, what they broadcast and received
  state->wheels = ep.wheels;
  for (int r = 0; r < config_.robots; ++r) {
    state->robots.push_back(world_.robots[r].GetPose(ep.data.get()));
    if (config_.profiles.Heterogeneous()) {  // each robot's own target sensor, for the viewer
      const SensorProfile& own = config_.profiles.profiles[ep.profile[r]];
      state->sensor_range.push_back(own.range);
      state->sensor_opening.push_back(own.opening);
    }
    AddNetworkState(RobotInputs(ep, r), ep.networks[r], state);
    state->carrying.push_back(ep.carrying[r]);
    const std::span<const Observation> entries = ep.memories[r].entries();
    state->posted.push_back(sharing && ep.step > 0 && !entries.empty() ? 1 : 0);
    for (const Observation& e : entries)
      state->memories.push_back({r, e.object, e.units, e.position, e.time});
    for (const Received<std::vector<Observation>>& m : ep.channel.Inbox(r))
      state->messages.push_back({m.sender, r, m.distance});
  }
  // the cluster of the moment
  state->clusters.push_back({ep.cluster.id, ep.cluster.units, ep.cluster.position});
  AddCounters(episode, state);
}

}  // namespace swarmsense
