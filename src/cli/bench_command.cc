// `swarmsense bench`: control steps per second of a scenario in each fidelity, single-threaded
// and on every thread, beside raw mj_step on the same compiled model.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>

#include "scenarios/foraging/foraging_episode.h"
#include "scenarios/foraging/foraging_scenario.h"
#include "scenarios/registry.h"
#include "src/cli/commands.h"
#include "src/core/rng.h"
#include "src/eval/thread_pool.h"
#include "src/evolution/ga.h"
#include "src/run/experiment_config.h"

namespace swarmsense {

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

constexpr int kBenchTrialSteps = 1000;

// Control steps per second of the full scenario step, always the same trial.
double FixedTrialSteps(const Scenario& scenario, const Genome& genome, uint64_t seed,
                       double seconds) {
  auto episode = scenario.NewEpisode();
  const int steps_per_trial = std::min(scenario.TrialSteps(), kBenchTrialSteps);
  long steps = 0;
  const Clock::time_point start = Clock::now();
  while (Seconds(start) < seconds) {
    scenario.Begin(*episode, genome, seed);
    for (int s = 0; s < steps_per_trial; ++s) scenario.Step(*episode);
    steps += steps_per_trial;
  }
  return steps / Seconds(start);
}

// The wheel commands of one trial, so raw physics can replay the very same trajectory.
std::vector<std::pair<double, double>> RecordWheels(const ForagingScenario& scenario,
                                                    const Genome& genome, uint64_t seed) {
  auto episode = scenario.NewEpisode();
  auto& ep = static_cast<ForagingEpisode&>(*episode);
  std::vector<std::pair<double, double>> wheels;
  scenario.Begin(ep, genome, seed);
  for (int s = 0; s < std::min(scenario.TrialSteps(), kBenchTrialSteps); ++s) {
    scenario.Step(ep);
    wheels.emplace_back(ep.wheel_left, ep.wheel_right);
  }
  return wheels;
}

// Control steps per second of raw physics (Drive + mj_step only) along a recorded trial.
double RawSteps(const ForagingScenario& scenario, const Genome& genome, uint64_t seed,
                const std::vector<std::pair<double, double>>& wheels, double seconds) {
  const ForagingWorld& w = scenario.world();
  auto episode = scenario.NewEpisode();
  auto& ep = static_cast<ForagingEpisode&>(*episode);
  long steps = 0;
  const Clock::time_point start = Clock::now();
  while (Seconds(start) < seconds) {
    scenario.Begin(ep, genome, seed);
    mjData* d = ep.data.get();
    for (const auto& [left, right] : wheels)
      for (int i = 0; i < w.substeps; ++i) {
        w.robot.Drive(d, left, right);
        mj_step(w.model.get(), d);
      }
    steps += static_cast<long>(wheels.size());
  }
  return steps / Seconds(start);
}

// Total control steps per second with one independent trial stream per thread.
double ParallelSteps(const Scenario& scenario, const Genome& genome, double seconds, int threads) {
  std::vector<double> rates(threads);
  std::vector<std::thread> workers;
  for (int t = 0; t < threads; ++t)
    workers.emplace_back([&, t] { rates[t] = FixedTrialSteps(scenario, genome, 1, seconds); });
  for (std::thread& worker : workers) worker.join();
  double total = 0;
  for (double rate : rates) total += rate;
  return total;
}

}  // namespace

int CommandBench(const CliArgs& args) {
  args.Check({"seconds", "threads", "fidelity"}, 0, 1);
  const std::string config = args.positional.empty()
                                 ? std::string(SWARMSENSE_SOURCE_DIR) + "/configs/foraging/dynamic.yaml"
                                 : args.positional[0];
  const double seconds = static_cast<double>(args.Integer("seconds", 3, 1, 3600));
  const int threads = ResolveThreads(static_cast<int>(args.Integer("threads", 0, 0, 1024)));
  std::printf("swarmsense bench: %s, %.0f s per measurement, %d threads\n", config.c_str(), seconds,
              threads);
  std::printf("%-10s %14s %14s %9s %16s %8s\n", "fidelity", "raw mj_step/s", "swarmsense/s",
              "overhead", "all threads/s", "speedup");
  std::vector<std::string> fidelities = {"kinematic", "wheeled"};
  if (args.Has("fidelity")) fidelities = {args.Get("fidelity", "")};
  for (const std::string& fidelity : fidelities) {
    const Experiment e = LoadExperiment(config, {{"fidelity", fidelity}}, ScenarioNames(), MakeScenario);
    const auto* foraging = dynamic_cast<const ForagingScenario*>(e.scenario.get());
    if (!foraging) {
      std::printf("bench measures the foraging scenario only for now\n");
      return 2;
    }
    // one genome of generation 0, the same for every measurement
    const Genome genome = InitialPopulation(e.evolution, e.scenario->GenomeLength(), e.seed)[0];
    // the same trial both ways, interleaved rounds, best of each: these machines are noisy
    const uint64_t seed = 1;
    const auto wheels = RecordWheels(*foraging, genome, seed);
    double raw = 0, ours = 0;
    for (int round = 0; round < 5; ++round) {
      raw = std::max(raw, RawSteps(*foraging, genome, seed, wheels, seconds / 5));
      ours = std::max(ours, FixedTrialSteps(*e.scenario, genome, seed, seconds / 5));
    }
    const double all = ParallelSteps(*e.scenario, genome, seconds, threads);
    std::printf("%-10s %14.0f %14.0f %8.1f%% %16.0f %7.2fx\n", fidelity.c_str(), raw, ours,
                100.0 * (raw / ours - 1.0), all, all / ours);
  }
  std::printf("(control step = 0.1 s simulated; overhead = sensors + network + task over raw "
              "physics)\n");
  return 0;
}

}  // namespace swarmsense
