#include "python/py_trial.h"

#include <cmath>
#include <utility>

#include "renderers/episode_renderer.h"
#include "src/config/frame_size.h"
#include "src/core/input_error.h"

namespace py = pybind11;

namespace swarmsense {

PyTrial::PyTrial(py::object owner, const Scenario& scenario, std::vector<double> genome,
                 uint64_t seed, int condition, bool exact, bool trace)
    : owner_(std::move(owner)),
      scenario_(scenario),
      trial_(scenario, std::move(genome)),
      condition_(condition),
      exact_(exact),
      tracing_(trace) {
  if (condition < 0 || condition >= scenario.Conditions())
    throw InputError("condition must be in 0.." + std::to_string(scenario.Conditions() - 1) +
                     " (exp.conditions), got " + std::to_string(condition));
  // the trial `replay --seed S --sample condition` runs
  const py::gil_scoped_release released;
  trial_.Begin(TrialId(seed, condition));
}

PyTrial::~PyTrial() = default;

py::array PyTrial::Reset(std::optional<uint64_t> seed) {
  {
    const py::gil_scoped_release released;
    const std::lock_guard<std::mutex> lock(mutex_);
    trial_.Begin(TrialId(seed.value_or(trial_.trial().seed), condition_));
    trace_.clear();
    if (renderer_) renderer_.reset();  // trails start again
  }
  return Observations();
}

py::tuple PyTrial::Step(
    const py::array_t<double, py::array::c_style | py::array::forcecast>& outputs) {
  CheckOutputs(outputs);
  {
    const py::gil_scoped_release released;
    const std::lock_guard<std::mutex> lock(mutex_);
    const std::span<const double> values(outputs.data(), outputs.size());
    if (tracing_)
      trial_.Step(values, [this](const Episode& episode) {
        scenario_.TraceRow(episode, &trace_.emplace_back());
      });
    else
      trial_.Step(values);
  }
  return py::make_tuple(Observations(), trial_.over());
}

py::tuple PyTrial::Result() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  const TrialResult result = trial_.Result();
  return py::make_tuple(result.fitness,
                        py::array_t<double>(py::ssize_t(result.terms.size()), result.terms.data()),
                        result.failure);
}

py::array_t<uint8_t> PyTrial::Render(int width, int height) {
  for (int side : {width, height})
    if (side < kMinFrameSide || side > kMaxFrameSide || side % 2 != 0)
      throw InputError("render size " + std::to_string(width) + "x" + std::to_string(height) +
                       ": each side must be even and in " + std::to_string(kMinFrameSide) + ".." +
                       std::to_string(kMaxFrameSide));
  py::array_t<uint8_t> out({py::ssize_t(height), py::ssize_t(width), py::ssize_t(3)});
  uint8_t* pixels = out.mutable_data();
  {
    const py::gil_scoped_release released;
    const std::lock_guard<std::mutex> lock(mutex_);
    // a renderer of this size (made on first use), its trails from the frames it drew
    if (!renderer_ || renderer_->width() != width || renderer_->height() != height)
      renderer_ = std::make_unique<EpisodeRenderer>(scenario_.SceneXml(condition_), width, height,
                                                    RenderStyle());
    SceneView view;
    scenario_.View(trial_.episode(), &view);
    renderer_->Observe(view);
    const Image& image =
        renderer_->Render(scenario_.PhysicsState(trial_.episode()), view, trial_.step());
    std::copy(image.rgb.begin(), image.rgb.end(), pixels);
  }
  return out;
}

py::array_t<double> PyTrial::Trace() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  const py::ssize_t columns = scenario_.TraceColumns().size();
  py::array_t<double> out({py::ssize_t(trace_.size()), columns});
  auto rows = out.mutable_unchecked<2>();
  for (size_t s = 0; s < trace_.size(); ++s)
    for (py::ssize_t c = 0; c < columns; ++c) rows(s, c) = trace_[s].at(c);
  return out;
}

std::vector<std::string> PyTrial::Agents() const {
  std::vector<std::string> names;
  for (int r = 0; r < trial_.robots(); ++r)
    names.push_back(trial_.layout().robot_kind + "_" + std::to_string(r));
  return names;
}

py::array PyTrial::Observations() const {
  const std::span<const double> inputs = trial_.Inputs();
  const py::ssize_t robots = trial_.robots(), count = trial_.inputs();
  if (exact_) return py::array_t<double>({robots, count}, inputs.data());
  py::array_t<float> out({robots, count});
  float* values = out.mutable_data();
  for (size_t i = 0; i < inputs.size(); ++i) values[i] = static_cast<float>(inputs[i]);
  return out;
}

void PyTrial::CheckOutputs(
    const py::array_t<double, py::array::c_style | py::array::forcecast>& outputs) const {
  if (trial_.over()) throw std::logic_error("the trial is over: reset() it first");
  const int robots = trial_.robots(), count = trial_.outputs();
  if (outputs.ndim() != 2 || outputs.shape(0) != robots || outputs.shape(1) != count)
    throw InputError("actions must be of shape (" + std::to_string(robots) + ", " +
                     std::to_string(count) + ") (robots, outputs), got " +
                     py::str(py::tuple(py::cast(std::vector<py::ssize_t>(
                                 outputs.shape(), outputs.shape() + outputs.ndim()))))
                         .cast<std::string>());
  // network outputs: each in [0, 1], as a sigmoid gives them
  const double* v = outputs.data();
  for (int r = 0; r < robots; ++r)
    for (int k = 0; k < count; ++k)
      if (!(v[r * count + k] >= 0 && v[r * count + k] <= 1))
        throw InputError("action " + trial_.layout().output_names.at(k) + " of " + Agents()[r] +
                         " is " + py::repr(py::float_(v[r * count + k])).cast<std::string>() +
                         "; network outputs are in [0, 1]");
}

}  // namespace swarmsense
