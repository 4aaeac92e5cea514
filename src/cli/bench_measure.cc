#include "src/cli/bench_measure.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "src/cli/round_speedup.h"
#include "src/core/rng.h"
#include "src/eval/evaluator.h"
#include "src/eval/thread_pool.h"
#include "src/evolution/ga.h"
#include "src/physics/mujoco_runtime.h"

namespace swarmsense {

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

constexpr int kBenchTrialSteps = 1000;  // the one-genome figures loop over this many steps

// What the scenario handed to MuJoCo before each mj_step of one trial: qvel (the kinematic
// fidelity's commands), ctrl (the wheeled and aquatic fidelities') and xfrc_applied (the
// aquatic hulls' buoyancy).
struct Recording {
  std::vector<std::vector<mjtNum>> qvel, ctrl, xfrc;
  int control_steps = 0;
};
Recording* g_recording = nullptr;  // the bench's recorder, one recording pass at a time

void RecordControls(const mjModel* m, mjData* d) {
  g_recording->qvel.emplace_back(d->qvel, d->qvel + m->nv);
  g_recording->ctrl.emplace_back(d->ctrl, d->ctrl + m->nu);
  g_recording->xfrc.emplace_back(d->xfrc_applied, d->xfrc_applied + 6 * m->nbody);
}

// Control steps per second of the full scenario step, always the same trial, in an episode
// allocated beforehand (as the evaluator's workers reuse theirs).
double ScenarioSteps(const Scenario& scenario, Episode* episode, const Genome& genome,
                     const TrialId& trial, double seconds) {
  const int steps_per_trial = std::min(scenario.TrialSteps(), kBenchTrialSteps);
  long steps = 0;
  const Clock::time_point start = Clock::now();
  while (Seconds(start) < seconds) {
    scenario.Begin(*episode, genome, trial);
    for (int s = 0; s < steps_per_trial; ++s) scenario.Step(*episode);
    steps += steps_per_trial;
  }
  return steps / Seconds(start);
}

// Records one trial's MuJoCo inputs (mjcb_control sees them just before actuation), in
// `episode`.
Recording Record(const Scenario& scenario, Episode* episode, const Genome& genome,
                 const TrialId& trial) {
  Recording recording;
  g_recording = &recording;
  mjcb_control = RecordControls;
  scenario.Begin(*episode, genome, trial);
  recording.qvel.clear();
  recording.ctrl.clear();
  recording.xfrc.clear();
  recording.control_steps = std::min(scenario.TrialSteps(), kBenchTrialSteps);
  for (int s = 0; s < recording.control_steps; ++s) scenario.Step(*episode);
  mjcb_control = nullptr;
  g_recording = nullptr;
  return recording;
}

// What mj_step reads of mjData besides the inputs the recording sets: the state, the
// solver's warm start and the applied forces (a full mj_copyData would cost as much as a
// pass in the largest scenes).
struct StepState {
  std::vector<mjtNum> qpos, qvel, act, warmstart, qfrc, mocap_pos, mocap_quat;
  mjtNum time = 0;
  StepState(const mjModel* m, const mjData* d)
      : qpos(d->qpos, d->qpos + m->nq),
        qvel(d->qvel, d->qvel + m->nv),
        act(d->act, d->act + m->na),
        warmstart(d->qacc_warmstart, d->qacc_warmstart + m->nv),
        qfrc(d->qfrc_applied, d->qfrc_applied + m->nv),
        mocap_pos(d->mocap_pos, d->mocap_pos + 3 * m->nmocap),
        mocap_quat(d->mocap_quat, d->mocap_quat + 4 * m->nmocap),
        time(d->time) {}
  void Restore(mjData* d) const {
    std::copy(qpos.begin(), qpos.end(), d->qpos);
    std::copy(qvel.begin(), qvel.end(), d->qvel);
    std::copy(act.begin(), act.end(), d->act);
    std::copy(warmstart.begin(), warmstart.end(), d->qacc_warmstart);
    std::copy(qfrc.begin(), qfrc.end(), d->qfrc_applied);
    std::copy(mocap_pos.begin(), mocap_pos.end(), d->mocap_pos);
    std::copy(mocap_quat.begin(), mocap_quat.end(), d->mocap_quat);
    d->time = time;
  }
};

// Control steps per second of raw physics along the recorded trial: qvel, ctrl and applied
// forces as the scenario set them, then mj_step, nothing else, in the episode's own mjData.
double RawSteps(const Scenario& scenario, Episode* episode, const Genome& genome,
                const TrialId& trial, const Recording& recording, double seconds) {
  scenario.Begin(*episode, genome, trial);
  const mjModel* m = scenario.PhysicsModel(*episode);
  mjData* d = const_cast<mjData*>(scenario.PhysicsState(*episode));  // the episode's own, not const
  const StepState start_state(m, d);
  const size_t substeps = recording.qvel.size();
  long steps = 0;
  const Clock::time_point start = Clock::now();
  while (Seconds(start) < seconds) {
    start_state.Restore(d);
    for (size_t i = 0; i < substeps; ++i) {
      std::copy(recording.qvel[i].begin(), recording.qvel[i].end(), d->qvel);
      std::copy(recording.ctrl[i].begin(), recording.ctrl[i].end(), d->ctrl);
      std::copy(recording.xfrc[i].begin(), recording.xfrc[i].end(), d->xfrc_applied);
      mj_step(m, d);
    }
    steps += recording.control_steps;
  }
  return steps / Seconds(start);
}

// Control steps per second of each thread, one per episode, each running the same trial,
// all started together.
std::vector<double> ParallelSteps(const Scenario& scenario,
                                  const std::vector<std::unique_ptr<Episode>>& episodes,
                                  const Genome& genome, const TrialId& trial, double seconds) {
  const int threads = static_cast<int>(episodes.size());
  std::vector<double> rates(threads);
  std::vector<std::thread> workers;
  for (int t = 0; t < threads; ++t)
    workers.emplace_back(
        [&, t] { rates[t] = ScenarioSteps(scenario, episodes[t].get(), genome, trial, seconds); });
  for (std::thread& worker : workers) worker.join();
  return rates;
}

// Control steps per second of one batch of full-length trials on `pool`.
double EvolutionBatch(const Scenario& scenario, ThreadPool& pool,
                      const std::vector<Genome>& genomes, const std::vector<uint64_t>& seeds) {
  const Clock::time_point start = Clock::now();
  Evaluator evaluator(scenario, pool);  // set-up included: episodes are made here
  evaluator.Run(genomes, seeds);
  const double trials = static_cast<double>(genomes.size() * seeds.size());
  return trials * scenario.TrialSteps() / Seconds(start);
}

}  // namespace

void ResetPeakMemory() {
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
}

double PeakMemoryMb() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB
  return 0;
}

BenchFigures MeasureOneGenome(const Scenario& scenario, const Genome& genome, int sample,
                              double seconds, int threads, int rounds) {
  const TrialId trial(1, sample);
  ResetPeakMemory();
  // one episode per thread, made once (the evaluator's workers keep theirs); the first also
  // records the trial and runs the one-thread figures
  std::vector<std::unique_ptr<Episode>> episodes;
  for (int t = 0; t < std::max(threads, 1); ++t) episodes.push_back(scenario.NewEpisode());
  Episode* episode = episodes.front().get();
  const Recording recording = Record(scenario, episode, genome, trial);
  BenchFigures f;
  f.threads = threads;
  // interleaved rounds, best of each kind; the speedup from one round's own pair
  const double slice = seconds / rounds;
  for (int round = 0; round < rounds; ++round) {
    f.raw = std::max(f.raw, RawSteps(scenario, episode, genome, trial, recording, slice));
    const double one = ScenarioSteps(scenario, episode, genome, trial, slice);
    f.scenario = std::max(f.scenario, one);
    const RoundSpeedup r =
        SameRoundSpeedup(one, ParallelSteps(scenario, episodes, genome, trial, slice));
    if (r.all <= f.parallel) continue;
    f.parallel = r.all;
    f.speedup = r.speedup;
    f.thread_efficiency = r.per_thread;
  }
  f.peak_mb = PeakMemoryMb();
  return f;
}

EvolutionFigures MeasureEvolution(const Scenario& scenario, const EvolutionConfig& evolution,
                                  uint64_t seed, int genomes, int threads, int rounds) {
  // one sample per condition, as a generation of experiment B draws them
  std::vector<uint64_t> seeds;
  for (int s = 0; s < scenario.Conditions(); ++s)
    seeds.push_back(DeriveSeed(seed, RngPurpose::kEvolutionSample, {0, static_cast<uint64_t>(s)}));
  EvolutionFigures f;
  f.threads = threads;
  f.trials = genomes * static_cast<int>(seeds.size());
  ThreadPool one(1), all(threads);
  for (int round = 0; round < rounds; ++round) {
    // a new batch of random genomes each round
    std::vector<Genome> batch = InitialPopulation(evolution, scenario.GenomeLength(), seed + round);
    batch.resize(std::min<size_t>(batch.size(), genomes));
    const double one_rate = EvolutionBatch(scenario, one, batch, seeds);
    const double all_rate = EvolutionBatch(scenario, all, batch, seeds);
    f.one_thread = std::max(f.one_thread, one_rate);
    if (all_rate > f.all_threads) f.all_threads = all_rate, f.speedup = all_rate / one_rate;
  }
  return f;
}

}  // namespace swarmsense
