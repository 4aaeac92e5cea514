#include "scenarios/predator_prey/predator_prey_scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "scenarios/common/fault_inputs.h"
#include "scenarios/common/network_state.h"
#include "scenarios/common/robot_outputs.h"
#include "scenarios/common/start_layout.h"
#include "scenarios/common/swarm_spread.h"
#include "scenarios/common/thrust_view.h"
#include "scenarios/predator_prey/predator_prey_episode.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/sensors/cone_sensor.h"
#include "src/sensors/triangulation.h"

namespace swarmsense {

namespace {

constexpr int kPreyAttempts = 1000;  // uniform draws for a prey's free place

// True if `p` is at least `spacing` from every one of `others`.
bool Apart(const Vec2& p, std::span<const Vec2> others, double spacing) {
  for (const Vec2& q : others)
    if ((p - q).squaredNorm() < spacing * spacing) return false;
  return true;
}

// A uniform position in the arena (kPreyWallMargin from the walls).
Vec2 InArena(const PredatorPreyConfig& c, Rng& rng) {
  const double half = 0.5 * c.arena_size - kPreyWallMargin;
  const double x = rng.Uniform(-half, half);
  return Vec2(x, rng.Uniform(-half, half));
}

// Where a captured prey reappears: uniform in the arena, at least prey_clearance from every
// predator and clear of the other preys (the last draw if none of kPreyAttempts is).
Vec2 FreePreyPosition(const PredatorPreyConfig& c, const PredatorPreyWorld& w, Rng& rng,
                      std::span<const Vec2> predators, std::span<const Vec2> preys) {
  Vec2 p;
  for (int attempt = 0; attempt < kPreyAttempts; ++attempt) {
    p = InArena(c, rng);
    if (Apart(p, predators, c.prey_clearance) && Apart(p, preys, w.prey_spacing)) break;
  }
  return p;
}

// Start positions: predators spread over the variant's start square (start_layout.h), preys
// uniform in the arena, prey_clearance from that square and clear of every other body.
// InputError naming predator.start_square when they do not fit.
void PlaceStarts(const PredatorPreyConfig& c, const PredatorPreyWorld& w,
                 const PredatorPreyVariant& v, Rng& rng, std::vector<Vec2>* predators,
                 std::vector<Vec2>* preys) {
  *predators = SpreadStarts(v.start, v.combination.robots, w.predator_spacing, rng, c.start_where);
  const double predator_prey = 0.5 * (w.predator_spacing + w.prey_spacing);
  preys->clear();
  for (int j = 0; j < v.combination.preys; ++j) {
    int attempt = 0;
    Vec2 p;
    do {
      if (++attempt > kPreyAttempts)
        throw InputError(c.start_where + ": no free place for prey " + std::to_string(j) + " " +
                         ExactDouble(c.prey_clearance) +
                         " m (predator.prey_clearance) from the start square");
      p = InArena(c, rng);
    } while (v.start.DistanceTo(p) < c.prey_clearance || !Apart(p, *predators, predator_prey) ||
             !Apart(p, *preys, w.prey_spacing));
    preys->push_back(p);
  }
}

}  // namespace

PredatorPreyScenario::PredatorPreyScenario(const PredatorPreyConfig& config)
    : ScenarioBase("predator_prey", config, BuildPredatorPreyWorld) {
  SetSwarmNetwork(InputNames(), 2);
  // every combination's start fits (InputError before any trial otherwise)
  for (const PredatorPreyVariant& v : world_.variants) {
    Rng probe(0);
    std::vector<Vec2> predators, preys;
    PlaceStarts(config_, world_, v, probe, &predators, &preys);
  }
}

std::vector<std::string> PredatorPreyScenario::InputNames() const {
  std::vector<std::string> names;
  const auto add = [&names](const std::string& kind, int count) {
    for (int k = 0; k < count; ++k) names.push_back(kind + std::to_string(k));
  };
  if (config_.sensing == PreySensing::kIdeal) {
    add("prey", 4);
  } else {
    names.insert(names.end(), {"eye_left", "eye_right"});
    if (config_.sensing == PreySensing::kCollective) add("collective", 4);
  }
  add("robot", 4);
  add("wall", 4);
  return names;
}

std::vector<std::string> PredatorPreyScenario::GeneRoles() const {
  return config_.profiles.GeneRoles(CtrnnGeneRoles(layout_, InputNames(), {"left", "right"}, {}));
}

std::vector<std::string> PredatorPreyScenario::TermNames() const {
  return {"preys", "bootstrap", "robots", "preys_present", "dispersion", "prey_distance"};
}

std::vector<DescriptorAxis> PredatorPreyScenario::DescriptorAxes() const {
  // no mean distance in the square arena exceeds its diagonal (half of it about the centroid)
  const double diagonal = config_.arena_size * std::sqrt(2.0);
  return {{"dispersion", 0, diagonal / 2}, {"prey_distance", 0, diagonal}};
}

Descriptor PredatorPreyScenario::TrialDescriptor(const TrialResult& result) const {
  // a trial that failed before its result may lack its terms: the axes' low ends
  if (result.terms.size() < predator_prey_term::kCount) return {0, 0};
  return {result.terms[predator_prey_term::kDispersion],
          result.terms[predator_prey_term::kPreyDistance]};
}

std::string PredatorPreyScenario::ConditionName(int condition) const {
  const Combination& c = config_.combinations.at(condition);
  return std::to_string(c.robots) + " robots, " + std::to_string(c.preys) + " preys";
}

int PredatorPreyScenario::ShowcaseCondition() const {
  const std::vector<Combination>& all = config_.combinations;
  const auto largest =
      std::max_element(all.begin(), all.end(), [](const Combination& a, const Combination& b) {
        return std::make_pair(a.robots, a.preys) < std::make_pair(b.robots, b.preys);
      });
  return static_cast<int>(largest - all.begin());
}

std::unique_ptr<Episode> PredatorPreyScenario::NewEpisode() const {
  auto episode = std::make_unique<PredatorPreyEpisode>();
  for (const PredatorPreyVariant& v : world_.variants)
    episode->variant_data.push_back(MakeData(v.model.get()));
  return episode;
}

void PredatorPreyScenario::Begin(Episode& episode, std::span<const double> genome,
                                 const TrialId& trial) const {
  PredatorPreyEpisode& ep = Cast(episode);
  // the combination of this sample, its scene and fresh streams
  ep.variant = trial.sample % Conditions();
  const PredatorPreyVariant& v = world_.variants[ep.variant];
  const mjModel* m = v.model.get();
  ep.data = ep.variant_data[ep.variant].get();
  const int robots = v.combination.robots, preys = v.combination.preys;
  BeginTrial(ep, m, ep.data, trial, robots);
  ep.profile = config_.profiles.Assign(robots);
  ep.networks.clear();
  for (int r = 0; r < robots; ++r)
    ep.networks.emplace_back(layout_, config_.ctrnn,
                             config_.profiles.NetworkGenes(genome, ep.profile[r]));
  // predators spread in the start square, preys away from it, random headings
  std::vector<Vec2> predators, prey_starts;
  PlaceStarts(config_, world_, v, ep.world_rng, &predators, &prey_starts);
  for (int i = 0; i < robots; ++i)
    v.predators[i].SetPose(m, ep.data,
                           {predators[i].x(), predators[i].y(), ep.world_rng.Uniform(-M_PI, M_PI)});
  ep.prey_states.assign(preys, PreyState());
  for (int j = 0; j < preys; ++j) {
    v.preys[j].SetPose(m, ep.data,
                       {prey_starts[j].x(), prey_starts[j].y(), ep.world_rng.Uniform(-M_PI, M_PI)});
    ep.prey_states[j].spin_direction = ep.world_rng.Uniform() < 0.5 ? -1 : 1;
  }
  // per-robot buffers and accumulators
  ep.channel.Reset(robots, config_.comm_range);
  if (config_.faults.communication.Any())
    ep.channel.SetFaults(config_.faults.communication, ep.faults.ChannelSeed());
  ep.robot_grid = NeighborGrid(std::max(config_.robot_range, config_.prey_robot_range));
  ep.prey_grid = NeighborGrid(std::max(world_.prey_reach, 1e-6));
  ep.inputs.assign(robots * layout_.inputs, 0.0);
  ep.wheels.assign(2 * robots, 0.0);
  ep.sightings.assign(robots, PreySighting());
  ep.estimates.assign(robots, {});
  ep.tracks.assign(robots, {});
  ep.eye_max.assign(robots, 0.0);
  ep.prey_wheels.assign(2 * preys, 0.0);
  ep.captured_now.assign(preys, 0);
  ep.captured = 0;
  ep.bootstrap_sum = 0;
  ep.dispersion_sum = ep.prey_distance_sum = 0;
  mj_forward(m, ep.data);
}

// Poses of every robot now, and the predators' neighbour grid.
static void ReadPoses(const PredatorPreyVariant& v, PredatorPreyEpisode& ep) {
  ep.predators.clear();
  ep.predator_positions.clear();
  for (const DiffDrive& robot : v.predators) {
    ep.predators.push_back(robot.GetPose(ep.data));
    ep.predator_positions.push_back(ep.predators.back().position());
  }
  ep.preys.clear();
  ep.prey_positions.clear();
  for (const DiffDrive& robot : v.preys) {
    ep.preys.push_back(robot.GetPose(ep.data));
    ep.prey_positions.push_back(ep.preys.back().position());
  }
  ep.robot_grid.Build(ep.predator_positions);
  ep.prey_grid.Build(ep.prey_positions);
}

// The prey in either eye's view whose bearing is closest to the robot's heading, among the
// preys `near` (indices in increasing order, every prey within the eyes' range among them).
static PreySighting BestSighting(const SensorProfile& eyes, const PredatorPreyWorld& w,
                                 const PredatorPreyEpisode& ep, const Pose2& pose,
                                 std::span<const int> near) {
  PreySighting best;
  double best_off = INFINITY;
  const double half = 0.5 * eyes.opening;
  for (int j : near) {
    // in range, then inside one of the eyes' cones (eyes sit at the centre)
    const Vec2 offset = ep.prey_positions[j] - pose.position();
    if (offset.squaredNorm() >= eyes.range * eyes.range) continue;
    const double bearing = WrapAngle(std::atan2(offset.y(), offset.x()) - pose.heading);
    bool seen = false;
    for (const SensorMount& eye : w.eyes)
      seen = seen || std::fabs(WrapAngle(bearing - eye.direction)) < half;
    if (seen && std::fabs(bearing) < best_off) best_off = std::fabs(bearing), best = {j, bearing};
  }
  return best;
}

// Every track of one predator one control step on.
static void PredictTracks(const PredatorPreyConfig& c, std::vector<PreyTrack>& tracks) {
  for (PreyTrack& t : tracks) t.filter.Predict(c.control_dt);
}

// This step's bearing lines towards `prey` fused into its track (a new track starts at `now`,
// the lines' own estimate); tracks stay sorted by prey index.
static void FuseIntoTrack(const PredatorPreyConfig& c, int step, int prey, const Vec2& now,
                          std::span<const Bearing> lines, std::vector<PreyTrack>* tracks) {
  auto it = std::lower_bound(tracks->begin(), tracks->end(), prey,
                             [](const PreyTrack& t, int p) { return t.prey < p; });
  if (it == tracks->end() || it->prey != prey) {
    tracks->insert(it, PreyTrack{prey, step, BearingTrack(c.tracker, now)});
    return;
  }
  for (const Bearing& line : lines) it->filter.Update(line);
  it->last_seen = step;
}

// Drops the tracks nobody saw for longer than the timeout; the others' positions are the
// predator's estimates.
static void TrackEstimates(const PredatorPreyConfig& c, int step, std::vector<PreyTrack>* tracks,
                           std::vector<Vec2>* estimates) {
  const double timeout_steps = c.track_timeout / c.control_dt;
  std::erase_if(*tracks, [&](const PreyTrack& t) { return step - t.last_seen > timeout_steps; });
  for (const PreyTrack& t : *tracks) estimates->push_back(t.filter.position());
}

// Estimated prey positions (world) from this robot's own sighting and last step's messages.
static void EstimatePreys(const PredatorPreyConfig& c, PredatorPreyEpisode& ep, int r) {
  const Pose2& me = ep.predators[r];
  const Rotation2 rotation(me.heading);
  // bearing lines in the world frame, tagged by prey
  thread_local std::vector<std::pair<int, Bearing>> lines;
  lines.clear();
  if (ep.sightings[r].prey >= 0)
    lines.push_back({ep.sightings[r].prey, {me.position(), me.Direction(ep.sightings[r].bearing)}});
  for (const Received<PreySighting>& m : ep.channel.Inbox(r)) {
    const Vec2 origin = me.position() + rotation * m.sender_position;
    const double angle = me.heading + m.sender_heading + m.payload.bearing;
    lines.push_back({m.payload.prey, {origin, Vec2(std::cos(angle), std::sin(angle))}});
  }
  std::stable_sort(lines.begin(), lines.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  // one estimate per prey: this step's lines alone, or fused into its track
  ep.estimates[r].clear();
  if (c.kalman_fusion) PredictTracks(c, ep.tracks[r]);
  thread_local std::vector<Bearing> group;
  for (size_t i = 0; i < lines.size();) {
    group.clear();
    const int prey = lines[i].first;
    for (; i < lines.size() && lines[i].first == prey; ++i) group.push_back(lines[i].second);
    const bool exact = c.exact_triangulation && group.size() >= 2;
    const Vec2 now =
        exact ? ep.prey_positions[prey] : EstimateFromBearings(group, c.assumed_distance);
    if (c.kalman_fusion)
      FuseIntoTrack(c, ep.step, prey, now, group, &ep.tracks[r]);
    else
      ep.estimates[r].push_back(now);
  }
  if (c.kalman_fusion) TrackEstimates(c, ep.step, &ep.tracks[r], &ep.estimates[r]);
}

// Every input of predator r (layout in the header), and its sighting for this step.
static void SensePredator(const PredatorPreyConfig& c, const PredatorPreyWorld& w,
                          const PredatorPreyVariant& v, PredatorPreyEpisode& ep, int r,
                          int inputs) {
  const Pose2& pose = ep.predators[r];
  const Rotation2 rotation(pose.heading);
  double* in = ep.inputs.data() + r * inputs;
  int k = 0;
  // the preys within reach of its prey sensors (grid), in index order: the cones' readings
  // depend only on distances and angles, so they equal those over every prey
  thread_local std::vector<int> prey_near;
  thread_local std::vector<Vec2> preys;
  ep.prey_grid.Near(pose.position(), w.prey_reach, &prey_near);
  preys.clear();
  for (int j : prey_near) preys.push_back(ep.prey_positions[j]);
  // prey sensing of the setup, with the range and opening of the robot's profile
  const SensorProfile& own = c.profiles.profiles[ep.profile[r]];
  const double cos_half = w.cos_half_profile[ep.profile[r]];
  if (c.sensing == PreySensing::kIdeal) {
    ep.eye_max[r] = 0;
    for (const SensorMount& mount : w.ideal) {
      in[k] = ProximityReading(
          ClosestInCone(MountedCone(pose, rotation, mount, own.range, cos_half), preys), own.range);
      ep.eye_max[r] = std::max(ep.eye_max[r], in[k++]);
    }
  } else {
    for (const SensorMount& eye : w.eyes)
      in[k++] = BearingReading(
          BestAlignedInCone(MountedCone(pose, rotation, eye, own.range, cos_half), preys),
          own.opening);
    ep.eye_max[r] = std::max(in[0], in[1]);
    ep.sightings[r] = BestSighting(own, w, ep, pose, prey_near);
    // only a working eye that sees a prey makes a sighting (src/faults/trial_faults.h)
    if (ep.faults.SensorsFaulty() && !((in[0] > 0 && ep.faults.SensorWorking(r, ep.step, 0)) ||
                                       (in[1] > 0 && ep.faults.SensorWorking(r, ep.step, 1))))
      ep.sightings[r] = PreySighting();
  }
  if (c.sensing == PreySensing::kCollective) {
    EstimatePreys(c, ep, r);
    for (const SensorMount& mount : w.collective)
      in[k++] = ProximityReading(
          ClosestInCone(
              MountedCone(pose, rotation, mount, c.collective_range, w.cos_half_collective),
              ep.estimates[r]),
          c.collective_range);
  }
  // other predators nearby (neighbour grid, not all pairs; closest distances do not depend on
  // their order), all robot sensors in one pass, then walls
  thread_local std::vector<int> near;
  thread_local std::vector<Vec2> others;
  ep.robot_grid.Neighbors(r, c.robot_range, &near, false);
  others.clear();
  for (int j : near) others.push_back(ep.predator_positions[j]);
  ConeQuery cones[kRobotSensors];
  ConeHit hits[kRobotSensors];
  for (int s = 0; s < kRobotSensors; ++s)
    cones[s] = MountedCone(pose, rotation, w.robot[s], c.robot_range, w.cos_half_robot);
  ClosestInCones(cones, others, hits);
  for (int s = 0; s < kRobotSensors; ++s) in[k++] = ProximityReading(hits[s], c.robot_range);
  for (size_t s = 0; s < w.wall.size(); ++s)
    in[k++] = ReadRaySensor(v.model.get(), ep.data, MountOrigin(pose, rotation, w.wall[s]),
                            rotation.c, rotation.s, w.sensor_height, w.wall_rays[s], v.obstacles);
}

// SPEC's flee rule: still when no predator is sensed; spin while blocked (and a few steps
// more); else run straight ahead.
static void PreyDecides(const PredatorPreyConfig& c, const PredatorPreyWorld& w,
                        const PredatorPreyVariant& v, PredatorPreyEpisode& ep, int j) {
  const Pose2& pose = ep.preys[j];
  const Rotation2 rotation(pose.heading);
  // predators within reach of its robot sensors (neighbour grid, not all robots)
  thread_local std::vector<int> near;
  thread_local std::vector<Vec2> predators;
  ep.robot_grid.Near(pose.position(), c.prey_robot_range, &near, false);
  predators.clear();
  for (int i : near) predators.push_back(ep.predator_positions[i]);
  ConeQuery cones[kRobotSensors];
  ConeHit hits[kRobotSensors];
  for (int s = 0; s < kRobotSensors; ++s)
    cones[s] =
        MountedCone(pose, rotation, w.prey_robot[s], c.prey_robot_range, w.cos_half_prey_robot);
  ClosestInCones(cones, predators, hits);
  bool any = false, ahead = false;
  for (int s = 0; s < kRobotSensors; ++s) {
    const bool seen = hits[s].target >= 0;
    any = any || seen;
    ahead = ahead || (seen && s == 0);
  }
  bool wall = false;
  for (size_t s = 0; s < w.prey_wall.size(); ++s)
    wall = wall || ReadRaySensor(v.model.get(), ep.data,
                                 MountOrigin(pose, rotation, w.prey_wall[s]), rotation.c,
                                 rotation.s, w.sensor_height, w.prey_wall_rays[s], v.obstacles) > 0;
  PreyState& state = ep.prey_states[j];
  double left = 0, right = 0;
  if (!any) {
    state.spin_left = 0;
  } else if (ahead || wall || state.spin_left > 0) {
    state.spin_left = (ahead || wall) ? c.prey_spin_steps : state.spin_left - 1;
    left = -state.spin_direction * c.prey_speed;
    right = state.spin_direction * c.prey_speed;
  } else {
    left = right = c.prey_speed;
  }
  ep.prey_wheels[2 * j] = left;
  ep.prey_wheels[2 * j + 1] = right;
}

// Whether any of `points` is within `radius` of `centre` (|p - centre| <= radius, the square
// root taken only where the squared distance is within rounding of radius^2: bit-identical).
static bool AnyWithin(std::span<const Vec2> points, const Vec2& centre, double radius) {
  const double far2 = radius * radius * (1 + 1e-9);
  for (const Vec2& p : points) {
    const double d2 = (p - centre).squaredNorm();
    if (d2 <= far2 && std::sqrt(d2) <= radius) return true;
  }
  return false;
}

void PredatorPreyScenario::Sense(Episode& episode) const {
  PredatorPreyEpisode& ep = Cast(episode);
  const PredatorPreyVariant& v = world_.variants[ep.variant];
  const int robots = v.combination.robots;
  // poses, then last step's messages arrive
  ReadPoses(v, ep);
  for (int r = 0; r < robots; ++r) ep.channel.SetMuted(r, ep.faults.Muted(r, ep.step));
  if (config_.sensing == PreySensing::kCollective) ep.channel.Deliver(ep.predators);
  // every predator senses (and broadcasts what it saw)
  for (int r = 0; r < robots; ++r) {
    SensePredator(config_, world_, v, ep, r, layout_.inputs);
    ep.faults.ApplySensors(r, ep.step, RobotInputs(ep, r));
    if (config_.sensing == PreySensing::kCollective && ep.sightings[r].prey >= 0)
      ep.channel.Post(r, ep.predators[r], ep.sightings[r]);
  }
}

void PredatorPreyScenario::Act(Episode& episode, std::span<const double> outputs) const {
  PredatorPreyEpisode& ep = Cast(episode);
  const PredatorPreyVariant& v = world_.variants[ep.variant];
  const mjModel* m = v.model.get();
  const int robots = v.combination.robots, preys = v.combination.preys;
  // every predator thinks and drives
  for (int r = 0; r < robots; ++r) ThinkAndDrive(ep, outputs, r, config_.predator_speed);
  for (int j = 0; j < preys; ++j) PreyDecides(config_, world_, v, ep, j);
  // physics
  StepPhysics(m, ep.data, v.speed_limit, [&] {
    for (int r = 0; r < robots; ++r)
      v.predators[r].Drive(ep.data, ep.wheels[2 * r], ep.wheels[2 * r + 1]);
    for (int j = 0; j < preys; ++j)
      v.preys[j].Drive(ep.data, ep.prey_wheels[2 * j], ep.prey_wheels[2 * j + 1]);
    v.walls.Clip(m, ep.data);
  });
  // captures at the new positions; a captured prey reappears away from every predator
  std::vector<Vec2>& predators_now = ep.predators_now;
  std::vector<Vec2>& preys_now = ep.preys_now;
  predators_now.clear();
  preys_now.clear();
  for (const DiffDrive& robot : v.predators)
    predators_now.push_back(robot.GetPose(ep.data).position());
  for (const DiffDrive& robot : v.preys) preys_now.push_back(robot.GetPose(ep.data).position());
  for (int j = 0; j < preys; ++j) {
    const Vec2 prey = preys_now[j];
    const bool caught = AnyWithin(predators_now, prey, config_.capture_radius);
    ep.captured_now[j] = caught;
    if (!caught) continue;
    ++ep.captured;
    preys_now[j] = Vec2(INFINITY, INFINITY);  // its old place is free
    const Vec2 p = FreePreyPosition(config_, world_, ep.world_rng, predators_now, preys_now);
    preys_now[j] = p;
    v.preys[j].SetPose(m, ep.data, {p.x(), p.y(), ep.world_rng.Uniform(-M_PI, M_PI)});
    ep.prey_states[j].spin_left = 0;
  }
  // bootstrap: the best eye reading of every robot this step
  for (int r = 0; r < robots; ++r) ep.bootstrap_sum += ep.eye_max[r];
  // the behaviour descriptor's measures, after the replacements
  ep.dispersion_sum += MeanDistanceToCentroid(predators_now);
  ep.prey_distance_sum += MeanDistanceToClosest(predators_now, preys_now);
  ++ep.step;
}

TrialResult PredatorPreyScenario::Result(const Episode& episode) const {
  const PredatorPreyEpisode& ep = Cast(episode);
  const Combination& combination = world_.variants[ep.variant].combination;
  const double bootstrap = ep.bootstrap_sum * config_.bootstrap_weight;
  TrialResult r;
  const double steps = std::max(ep.step, 1);
  r.terms = {static_cast<double>(ep.captured),
             bootstrap,
             static_cast<double>(combination.robots),
             static_cast<double>(combination.preys),
             ep.dispersion_sum / steps,
             ep.prey_distance_sum / steps};
  r.fitness = (ep.captured + bootstrap) / combination.robots;
  return r;
}

std::string PredatorPreyScenario::SceneXml(int condition) const {
  return world_.variants.at(condition % Conditions()).display_xml;
}

const mjModel* PredatorPreyScenario::PhysicsModel(const Episode& episode) const {
  return world_.variants[Cast(episode).variant].model.get();
}

const mjData* PredatorPreyScenario::PhysicsState(const Episode& episode) const {
  return Cast(episode).data;
}

void PredatorPreyScenario::View(const Episode& episode, SceneView* view) const {
  const PredatorPreyEpisode& ep = Cast(episode);
  const PredatorPreyVariant& v = world_.variants[ep.variant];
  *view = SceneView();
  // target sensors of every predator (eyes or ideal sensors, its profile's), links, estimates
  for (int r = 0; r < v.combination.robots; ++r) {
    const Pose2 pose = v.predators[r].GetPose(ep.data);
    view->robots.push_back(pose.position());
    AddThrusts(v.predators[r], ep.data, view);
    const SensorProfile& own =
        config_.profiles.profiles[config_.profiles.Of(r, v.combination.robots)];
    for (const SensorMount& mount :
         config_.sensing == PreySensing::kIdeal ? world_.ideal : world_.eyes)
      view->sectors.push_back(
          {MountOrigin(pose, mount), pose.heading + mount.direction, own.range, own.opening, 0});
  }
  for (const DiffDrive& prey : v.preys) AddThrusts(prey, ep.data, view);
  for (int r = 0; r < v.combination.robots && r < static_cast<int>(ep.estimates.size()); ++r) {
    for (const Received<PreySighting>& m : ep.channel.Inbox(r))
      view->links.push_back({ep.predator_positions.at(m.sender), ep.predator_positions.at(r)});
    for (const Vec2& estimate : ep.estimates[r]) view->estimates.push_back(estimate);
  }
  const double half = 0.5 * config_.arena_size + config_.wall_thickness;
  view->frame_half_extent = Vec2(half, half);
  view->time = ep.step * config_.control_dt;
  view->fitness = Result(episode).fitness;
  char caption[128];
  std::snprintf(caption, sizeof(caption), "%s  %d robots  %d preys  captured %d",
                config_.setup_name.c_str(), v.combination.robots, v.combination.preys, ep.captured);
  view->caption = caption;
  view->sector_names[0] = (config_.sensing == PreySensing::kIdeal ? "ideal sensors " : "eyes ") +
                          config_.profiles.RangesText();
}

std::vector<std::string> PredatorPreyScenario::TraceColumns() const {
  std::vector<std::string> columns = {"step", "time", "captured", "fitness"};
  // robot 0's pose, wheels and inputs
  for (const char* name : {"x0", "y0", "heading0", "wheel_left0", "wheel_right0"})
    columns.push_back(name);
  for (const std::string& name : InputNames()) columns.push_back(name + "_0");
  return columns;
}

void PredatorPreyScenario::TraceRow(const Episode& episode, std::vector<double>* row) const {
  const PredatorPreyEpisode& ep = Cast(episode);
  const Pose2 pose = world_.variants[ep.variant].predators[0].GetPose(ep.data);
  *row = {static_cast<double>(ep.step),
          ep.step * config_.control_dt,
          static_cast<double>(ep.captured),
          Result(episode).fitness,
          pose.x,
          pose.y,
          pose.heading,
          ep.wheels[0],
          ep.wheels[1]};
  row->insert(row->end(), ep.inputs.begin(), ep.inputs.begin() + layout_.inputs);
}

TrialStateLayout PredatorPreyScenario::StateLayout(const Episode&) const {
  TrialStateLayout layout = CommonStateLayout(InputNames(), {"left", "right"});
  layout.estimates = true;
  layout.robot_kind = "predator";
  layout.prey_kind = "prey robot";
  const bool ideal = config_.sensing == PreySensing::kIdeal;
  layout.constants = {
      {"arena_size", config_.arena_size},
      {"capture_radius", config_.capture_radius},
      {"comm_range", config_.sensing == PreySensing::kCollective ? config_.comm_range : 0.0},
      {"eye_range", config_.eye_range},
      {"eye_opening", config_.eye_opening},
      {"collective_range", config_.collective_range},
      {"robot_range", config_.robot_range}};
  SetSectors(ideal ? world_.ideal : world_.eyes, ideal ? config_.ideal_range : config_.eye_range,
             ideal ? config_.ideal_opening : config_.eye_opening, &layout);
  return layout;
}

void PredatorPreyScenario::State(const Episode& episode, TrialState* state) const {
  const PredatorPreyEpisode& ep = Cast(episode);
  const PredatorPreyVariant& v = world_.variants[ep.variant];
  const int robots = v.combination.robots;
  const bool collective = config_.sensing == PreySensing::kCollective;
  ResetState(episode, state);
  // predators: pose, wheels, network, broadcast, what they received and estimated
  state->wheels = ep.wheels;
  for (int r = 0; r < robots; ++r) {
    state->robots.push_back(v.predators[r].GetPose(ep.data));
    if (config_.profiles.Heterogeneous()) {  // each robot's own target sensor, for the viewer
      const SensorProfile& own = config_.profiles.profiles[ep.profile[r]];
      state->sensor_range.push_back(own.range);
      state->sensor_opening.push_back(own.opening);
    }
    AddNetworkState(RobotInputs(ep, r), ep.networks[r], state);
    state->posted.push_back(collective && ep.step > 0 && ep.sightings[r].prey >= 0 ? 1 : 0);
    for (const Received<PreySighting>& m : ep.channel.Inbox(r))
      state->messages.push_back({m.sender, r, m.distance});
    for (const Vec2& estimate : ep.estimates[r]) state->estimates.push_back({r, estimate});
  }
  // prey robots, those captured this step marked
  for (int j = 0; j < v.combination.preys; ++j) {
    state->preys.push_back(v.preys[j].GetPose(ep.data));
    state->prey_state.push_back(ep.captured_now[j]);
  }
  AddCounters(episode, state);
}

}  // namespace swarmsense
