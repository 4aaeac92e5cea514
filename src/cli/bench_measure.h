// What `swarmsense bench` measures, one scenario at a time, in control steps per second.
//
//   raw:        mj_step alone along a recorded trial (the scenario's own qvel, ctrl and applied
//               forces before each step), on the same compiled model;
//   scenario:   the full scenario step (sense, network, task, physics) along the same trial,
//               one thread;
//   parallel:   the same on every thread at once, summed;
//   evolution:  what evolution does: fresh random genomes, full-length trials of every
//               condition, episode set-up included, on the evaluator's thread pool.
// Every figure is the best of several interleaved rounds (these machines are noisy), and the
// process's peak resident memory while the scene ran is read from /proc/self/status. A speedup
// over one thread is never a best of one kind over a best of the other: both figures come from
// the same round.
#pragma once

#include <vector>

#include "src/eval/scenario.h"
#include "src/evolution/ga.h"
#include "src/evolution/genome.h"

namespace swarmsense {

struct BenchFigures {
  double raw = 0;       // control steps per second, raw mj_step
  double scenario = 0;  // control steps per second, full step, one thread
  double parallel = 0;  // control steps per second, all threads together
  int threads = 1;
  double peak_mb = 0;  // peak resident memory of the process while measuring, MB
  // The round of the best `parallel`: its all-threads figure over the one-thread rate of the
  // same round, where that rate is the faster of the round's one-thread slice and of each of
  // its threads (so a machine that sped up between the slices cannot read above `threads`);
  // and each thread's rate over that same one-thread rate.
  double speedup = 0;
  std::vector<double> thread_efficiency;
  // sensing + network + task on top of raw physics, in percent
  double overhead_percent() const { return 100.0 * (raw / scenario - 1.0); }
  // the speedup per thread
  double efficiency() const { return speedup / threads; }
};

// The one-genome figures of sample `sample`'s condition: `rounds` interleaved rounds of
// `seconds / rounds` each, best of each kind.
BenchFigures MeasureOneGenome(const Scenario& scenario, const Genome& genome, int sample,
                              double seconds, int threads, int rounds);

struct EvolutionFigures {
  double one_thread = 0;   // control steps per second, best round
  double all_threads = 0;  // best round
  double speedup = 0;      // all threads over one thread in the round of the best all_threads
  int threads = 1;
  int trials = 0;  // trials per measurement
};

// Evolution-shaped figures: batches of `genomes` fresh random genomes x every condition, each
// a full-length trial, timed end to end on a pool of 1 and of `threads` threads (best of
// `rounds`, each round a new batch of genomes).
EvolutionFigures MeasureEvolution(const Scenario& scenario, const EvolutionConfig& evolution,
                                  uint64_t seed, int genomes, int threads, int rounds);

// Resets the process's peak resident memory to its current value (Linux clear_refs).
void ResetPeakMemory();
// The process's peak resident memory since the last reset, MB.
double PeakMemoryMb();

}  // namespace swarmsense
