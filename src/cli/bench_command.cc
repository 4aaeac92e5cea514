// `swarmsense bench`: control steps per second of a scenario in each fidelity, single-threaded
// and on every thread, beside raw mj_step on the same compiled model along the same trial.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>

#include "scenarios/registry.h"
#include "src/physics/diff_drive.h"
#include "src/physics/mujoco_runtime.h"
#include "src/cli/commands.h"
#include "src/eval/thread_pool.h"
#include "src/evolution/ga.h"
#include "src/core/files.h"
#include "src/run/experiment_config.h"

namespace swarmsense {

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

constexpr int kBenchTrialSteps = 1000;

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

// Records one trial's MuJoCo inputs (mjcb_control sees them just before actuation).
Recording Record(const Scenario& scenario, const Genome& genome, const TrialId& trial) {
  Recording recording;
  auto episode = scenario.NewEpisode();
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

// Control steps per second of raw physics along the recorded trial: qvel, ctrl and applied
// forces as the scenario set them, then mj_step, nothing else.
double RawSteps(const Scenario& scenario, Episode* episode, const Genome& genome,
                const TrialId& trial, const Recording& recording, double seconds) {
  scenario.Begin(*episode, genome, trial);
  const mjModel* m = scenario.PhysicsModel(*episode);
  thread_local DataPtr start_state, d;
  start_state.reset(mj_copyData(nullptr, m, scenario.PhysicsState(*episode)));
  d = MakeData(m);
  const size_t substeps = recording.qvel.size();
  long steps = 0;
  const Clock::time_point start = Clock::now();
  while (Seconds(start) < seconds) {
    mj_copyData(d.get(), m, start_state.get());
    for (size_t i = 0; i < substeps; ++i) {
      std::copy(recording.qvel[i].begin(), recording.qvel[i].end(), d->qvel);
      std::copy(recording.ctrl[i].begin(), recording.ctrl[i].end(), d->ctrl);
      std::copy(recording.xfrc[i].begin(), recording.xfrc[i].end(), d->xfrc_applied);
      mj_step(m, d.get());
    }
    steps += recording.control_steps;
  }
  return steps / Seconds(start);
}

// Total control steps per second with one thread per core, each running the same trial.
double ParallelSteps(const Scenario& scenario, const Genome& genome, const TrialId& trial,
                     double seconds, int threads) {
  std::vector<double> rates(threads);
  std::vector<std::thread> workers;
  for (int t = 0; t < threads; ++t)
    workers.emplace_back([&, t] {
      auto episode = scenario.NewEpisode();
      rates[t] = ScenarioSteps(scenario, episode.get(), genome, trial, seconds);
    });
  for (std::thread& worker : workers) worker.join();
  double total = 0;
  for (double rate : rates) total += rate;
  return total;
}

}  // namespace

int CommandBench(const CliArgs& args) {
  args.Check({"seconds", "threads", "fidelity", "sample"}, 0, 1);
  const std::string config = args.positional.empty() ? ResolveDataPath("configs/foraging/dynamic.yaml")
                                                     : args.positional[0];
  const double seconds = static_cast<double>(args.Integer("seconds", 3, 1, 3600));
  const int threads = ResolveThreads(static_cast<int>(args.Integer("threads", 0, 0, 1024)));
  std::vector<std::string> fidelities = FidelityNames();
  if (args.Has("fidelity")) fidelities = {args.Get("fidelity", "")};
  std::printf("swarmsense bench: %s, %.0f s per measurement, %d threads\n", config.c_str(), seconds,
              threads);
  std::printf("%-10s %-22s %14s %14s %9s %16s %8s\n", "fidelity", "condition", "raw mj_step/s",
              "swarmsense/s", "overhead", "all threads/s", "speedup");
  for (const std::string& fidelity : fidelities) {
    const Experiment e = LoadExperiment(config, {{"fidelity", fidelity}}, ScenarioNames(), MakeScenario);
    // one genome of generation 0 and one trial, the same for every measurement
    const Genome genome = InitialPopulation(e.evolution, e.scenario->GenomeLength(), e.seed)[0];
    const int sample = static_cast<int>(args.Integer("sample", e.scenario->Conditions() - 1, 0, 1000000));
    const TrialId trial(1, sample);
    const Recording recording = Record(*e.scenario, genome, trial);
    // interleaved rounds, best of each: these machines are noisy
    auto episode = e.scenario->NewEpisode();
    double raw = 0, ours = 0;
    for (int round = 0; round < 5; ++round) {
      raw = std::max(raw, RawSteps(*e.scenario, episode.get(), genome, trial, recording, seconds / 5));
      ours = std::max(ours, ScenarioSteps(*e.scenario, episode.get(), genome, trial, seconds / 5));
    }
    const double all = ParallelSteps(*e.scenario, genome, trial, seconds, threads);
    std::printf("%-10s %-22s %14.0f %14.0f %8.1f%% %16.0f %7.2fx\n", fidelity.c_str(),
                e.scenario->ConditionName(sample % e.scenario->Conditions()).c_str(), raw, ours,
                100.0 * (raw / ours - 1.0), all, all / ours);
  }
  std::printf("(control step = 0.1 s simulated; raw = mj_step alone along the same trial; overhead = "
              "sensors + network + task)\n");
  return 0;
}

}  // namespace swarmsense
