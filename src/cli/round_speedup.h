// The speedup of several threads over one, from one round of `bench` (issue 32).
//
// A round times one thread alone, then every thread at once. On these virtual machines the
// speed moves between the two, so the one-thread rate of the round is taken as the faster of
// the lone run and of each thread running beside the others: the speedup then never reads
// above the thread count (the sum of n rates is at most n times the fastest of them), and each
// thread's efficiency is its rate over that same one-thread rate.
#pragma once

#include <algorithm>
#include <vector>

namespace swarmsense {

struct RoundSpeedup {
  double all = 0;                  // control steps per second, the threads summed
  double speedup = 0;              // all / the round's one-thread rate, at most rates.size()
  std::vector<double> per_thread;  // each thread's rate / the round's one-thread rate
};

// `one`: control steps per second of the lone thread; `rates`: of each thread at once.
inline RoundSpeedup SameRoundSpeedup(double one, const std::vector<double>& rates) {
  RoundSpeedup r;
  double reference = one;
  for (double rate : rates) r.all += rate, reference = std::max(reference, rate);
  r.speedup = r.all / reference;
  for (double rate : rates) r.per_thread.push_back(rate / reference);
  return r;
}

}  // namespace swarmsense
