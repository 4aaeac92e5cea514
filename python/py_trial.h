// The Python module's trial stepped from Python (swarmsense.Trial, docs/python.md): an
// ExternalTrial of an experiment's scenario with numpy in and out, the GIL released while it
// steps and renders, one call at a time. The environments of swarmsense/envs.py build on it.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "src/eval/external_trial.h"

namespace swarmsense {

class EpisodeRenderer;

class PyTrial {
 public:
  // Trial (seed, condition) of `scenario` with `genome`, whose owner (the Python experiment)
  // it keeps alive; observations come as float32 or, with `exact`, float64 arrays; with
  // `trace`, a trace row is kept after every step.
  PyTrial(pybind11::object owner, const Scenario& scenario, std::vector<double> genome,
          uint64_t seed, int condition, bool exact, bool trace);
  ~PyTrial();

  // Begins the trial again (with seed `seed` when given); the first step's observations.
  pybind11::array Reset(std::optional<uint64_t> seed);
  // One control step on `outputs` (robots x outputs, each in [0, 1]): (observations, over).
  pybind11::tuple Step(const pybind11::array_t<double, pybind11::array::c_style |
                                                           pybind11::array::forcecast>& outputs);
  // The trial's result so far, as replay reports it: (fitness, terms array, failure text).
  pybind11::tuple Result() const;
  // The episode drawn by the OSMesa renderer: a (height, width, 3) uint8 array.
  pybind11::array_t<uint8_t> Render(int width, int height);
  // The trace rows kept so far: (steps, len(trace_columns)) float64.
  pybind11::array_t<double> Trace() const;

  std::vector<std::string> Agents() const;
  const ExternalTrial& trial() const { return trial_; }
  const Scenario& scenario() const { return scenario_; }
  uint64_t seed() const { return trial_.trial().seed; }
  int condition() const { return condition_; }

 private:
  pybind11::array Observations() const;
  void CheckOutputs(const pybind11::array_t<double, pybind11::array::c_style |
                                                        pybind11::array::forcecast>& outputs) const;

  pybind11::object owner_;
  const Scenario& scenario_;
  ExternalTrial trial_;
  int condition_;
  bool exact_, tracing_;
  std::vector<std::vector<double>> trace_;
  std::unique_ptr<EpisodeRenderer> renderer_;
  mutable std::mutex mutex_;  // one call at a time
};

}  // namespace swarmsense
