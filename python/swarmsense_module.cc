// The compiled part of the Python package `swarmsense` (swarmsense._core, docs/python.md): an
// experiment loaded from a config or a run folder, evaluated in batches on the evaluator's
// thread pool with the GIL released, and trials stepped from Python (python/py_trial.h) on
// which swarmsense/envs.py builds the PettingZoo and Gymnasium environments.
//
//   exp = swarmsense.Experiment("configs/foraging/experiment_a.yaml", {"trial.steps": 200})
//   out = exp.evaluate(genomes, generation=0)   # as evolve scores generation 0
//   rows = exp.post_evaluate(genome, samples=100)  # as evaluate's evaluation.csv
//   trial = swarmsense.Trial(exp, seed=7, condition=0)  # replay --seed 7's trial, step by step
//
// Bad input raises swarmsense.InputError (a ValueError) with the command line's message.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "python/py_trial.h"
#include "scenarios/registry.h"
#include "src/core/input_error.h"
#include "src/eval/evaluator.h"
#include "src/evolution/optimizer.h"
#include "src/run/evolution_run.h"
#include "src/run/experiment_config.h"
#include "src/run/post_evaluation.h"
#include "src/run/run_dir.h"

namespace py = pybind11;

namespace swarmsense {
namespace {

// A config key's value as the YAML text an override carries ("200", "true", "0.1").
std::string OverrideText(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::float_>(value)) return py::repr(value).cast<std::string>();
  return py::str(value).cast<std::string>();
}

// {"trial.steps": 200} as overrides, each naming itself in messages.
ConfigOverrides ToOverrides(const py::dict& overrides) {
  ConfigOverrides list;
  for (const auto& [key, value] : overrides) {
    const std::string name = py::str(key).cast<std::string>();
    list.push_back({name, OverrideText(value), "overrides['" + name + "']"});
  }
  return list;
}

// One loaded experiment and the pool its batches run on (made for the thread count asked).
class PyExperiment {
 public:
  PyExperiment(const std::string& config_path, const py::dict& overrides)
      : e_(LoadExperiment(config_path, ToOverrides(overrides), ScenarioNames(), MakeScenario)) {}

  // The run folder's own config.yaml.
  static std::unique_ptr<PyExperiment> FromRun(const std::string& run_dir,
                                               const py::dict& overrides) {
    const RunPaths paths(run_dir);
    RequireRunDir(paths);
    return std::make_unique<PyExperiment>(paths.config(), overrides);
  }

  const Experiment& experiment() const { return e_; }

  std::vector<std::string> Conditions() const {
    std::vector<std::string> names;
    for (int k = 0; k < e_.scenario->Conditions(); ++k)
      names.push_back(e_.scenario->ConditionName(k));
    return names;
  }

  // The optimizer's generation-0 population, as evolve starts it: an (N, genome_size) array.
  py::array_t<double> InitialPopulation() const {
    const std::vector<Genome> population = MakeOptimizer(e_.evolution, e_.scenario->GenomeLength(),
                                                         e_.seed, e_.scenario->DescriptorAxes())
                                               ->Population();
    const py::ssize_t size = e_.scenario->GenomeLength();
    py::array_t<double> out({py::ssize_t(population.size()), size});
    auto rows = out.mutable_unchecked<2>();
    for (size_t i = 0; i < population.size(); ++i)
      for (py::ssize_t j = 0; j < size; ++j) rows(i, j) = population[i][j];
    return out;
  }

  // Generation `generation`'s trials of every genome (rows of `genomes`), as evolve runs them.
  py::dict Evaluate(const py::array_t<double, py::array::c_style | py::array::forcecast>& genomes,
                    int generation, int samples, int threads) {
    const std::vector<Genome> population = Rows(genomes, "genomes");
    if (generation < 0)
      throw InputError("evaluate: generation must be >= 0, got " + std::to_string(generation));
    if (samples < 0)
      throw InputError("evaluate: samples must be >= 0 (0: evolution.samples), got " +
                       std::to_string(samples));
    const int count = samples > 0 ? samples : e_.evolution.samples;
    std::vector<uint64_t> seeds(count);
    for (int s = 0; s < count; ++s) seeds[s] = EvolutionSampleSeed(e_.seed, generation, s);
    std::vector<TrialResult> results;
    {
      const py::gil_scoped_release released;
      const std::lock_guard<std::mutex> lock(mutex_);
      results = Runner(threads).Run(population, seeds);
    }
    py::dict out = Tables(results, static_cast<int>(population.size()), count);
    out["fitness"] =
        py::array_t<double>(py::ssize_t(population.size()), MeanFitness(results, count).data());
    out["seeds"] = py::array_t<uint64_t>(py::ssize_t(count), seeds.data());
    return out;
  }

  // Trial (seed, condition) of `genome` (zeros when not given) step by step; seed None: the
  // seed `replay --sample condition` takes.
  std::unique_ptr<PyTrial> NewTrial(
      py::object self, std::optional<uint64_t> seed, int condition,
      std::optional<py::array_t<double, py::array::c_style | py::array::forcecast>> genome,
      bool exact, bool trace) const {
    const int size = e_.scenario->GenomeLength();
    Genome genes(size, 0.0);
    if (genome) {
      if (genome->ndim() != 1 || genome->shape(0) != size)
        throw InputError("genome must be a 1-d array of " + std::to_string(size) +
                         " genes (genome_size)");
      genes.assign(genome->data(), genome->data() + size);
    }
    return std::make_unique<PyTrial>(std::move(self), *e_.scenario, std::move(genes),
                                     seed.value_or(PostEvaluationSeed(e_.seed, condition)),
                                     condition, exact, trace);
  }

  // Post-evaluation of `genome` on `samples` fresh seeds per condition, as `swarmsense
  // evaluate --samples N` writes evaluation.csv: its columns, in its order.
  py::dict PostEvaluateGenome(
      const py::array_t<double, py::array::c_style | py::array::forcecast>& genome, int samples,
      int threads) {
    if (genome.ndim() != 1 || genome.shape(0) != e_.scenario->GenomeLength())
      throw InputError("post_evaluate: genome must be a 1-d array of " +
                       std::to_string(e_.scenario->GenomeLength()) + " genes (genome_size)");
    if (samples < 1)
      throw InputError("post_evaluate: samples must be >= 1, got " + std::to_string(samples));
    const Genome genes(genome.data(), genome.data() + genome.shape(0));
    const int count = samples * e_.scenario->Conditions();
    std::vector<TrialResult> trials;
    {
      const py::gil_scoped_release released;
      const std::lock_guard<std::mutex> lock(mutex_);
      ThreadPool pool(ThreadCount(threads));
      trials = PostEvaluate(*e_.scenario, genes, count, e_.seed, pool);
    }
    return Columns(trials);
  }

 private:
  // threads 0: the config's `threads` (whose 0 is one per hardware thread).
  int ThreadCount(int threads) const {
    if (threads < 0)
      throw InputError("threads must be >= 0 (0: the config's threads), got " +
                       std::to_string(threads));
    return threads > 0 ? threads : e_.threads;
  }

  // The evaluator on a pool of that many threads, kept while the count stays the same.
  Evaluator& Runner(int threads) {
    const int count = ThreadCount(threads);
    if (!evaluator_ || count != pool_threads_) {
      evaluator_.reset();
      pool_ = std::make_unique<ThreadPool>(count);
      evaluator_ = std::make_unique<Evaluator>(e_.EvolutionScenario(), *pool_);
      pool_threads_ = count;
    }
    return *evaluator_;
  }

  // The rows of an (N, genome_size) array.
  std::vector<Genome> Rows(const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
                           const std::string& what) const {
    const int size = e_.scenario->GenomeLength();
    if (a.ndim() != 2 || a.shape(1) != size)
      throw InputError("evaluate: " + what + " must be an array of shape (N, " +
                       std::to_string(size) + ") (genome_size " + std::to_string(size) + "), got " +
                       std::to_string(a.ndim()) + " dimensions" +
                       (a.ndim() == 2 ? " and " + std::to_string(a.shape(1)) + " columns" : ""));
    std::vector<Genome> rows(a.shape(0));
    for (py::ssize_t i = 0; i < a.shape(0); ++i) rows[i].assign(a.data(i, 0), a.data(i, 0) + size);
    return rows;
  }

  // sample_fitness (N, S), terms (N, S, T) and failed (N, S) of genome-major results.
  py::dict Tables(const std::vector<TrialResult>& results, int genomes, int samples) const {
    const py::ssize_t terms = e_.scenario->TermNames().size();
    py::array_t<double> fitness({py::ssize_t(genomes), py::ssize_t(samples)});
    py::array_t<double> values({py::ssize_t(genomes), py::ssize_t(samples), terms});
    py::array_t<bool> failed({py::ssize_t(genomes), py::ssize_t(samples)});
    auto f = fitness.mutable_unchecked<2>();
    auto v = values.mutable_unchecked<3>();
    auto x = failed.mutable_unchecked<2>();
    for (size_t i = 0; i < results.size(); ++i) {
      const int g = static_cast<int>(i) / samples, s = static_cast<int>(i) % samples;
      f(g, s) = results[i].fitness;
      x(g, s) = results[i].failed;
      for (py::ssize_t t = 0; t < terms; ++t) v(g, s, t) = results[i].terms.at(t);
    }
    py::dict out;
    out["sample_fitness"] = fitness;
    out["terms"] = values;
    out["failed"] = failed;
    return out;
  }

  // evaluation.csv's columns: sample, seed, fitness, every term, failed.
  py::dict Columns(const std::vector<TrialResult>& trials) const {
    const py::ssize_t n = trials.size();
    py::array_t<int64_t> sample(n);
    py::array_t<uint64_t> seed(n);
    py::array_t<double> fitness(n);
    py::array_t<bool> failed(n);
    const std::vector<std::string> names = e_.scenario->TermNames();
    // one array per term (copies of a py::array_t would share one buffer)
    std::vector<py::array_t<double>> terms;
    for (size_t t = 0; t < names.size(); ++t) terms.emplace_back(n);
    for (py::ssize_t k = 0; k < n; ++k) {
      sample.mutable_at(k) = k;
      seed.mutable_at(k) = trials[k].seed;
      fitness.mutable_at(k) = trials[k].fitness;
      failed.mutable_at(k) = trials[k].failed;
      for (size_t t = 0; t < names.size(); ++t) terms[t].mutable_at(k) = trials[k].terms.at(t);
    }
    py::dict out;
    out["sample"] = sample;
    out["seed"] = seed;
    out["fitness"] = fitness;
    for (size_t t = 0; t < names.size(); ++t) out[py::str(names[t])] = terms[t];
    out["failed"] = failed;
    return out;
  }

  Experiment e_;
  std::mutex mutex_;  // one batch at a time per experiment
  std::unique_ptr<ThreadPool> pool_;
  std::unique_ptr<Evaluator> evaluator_;
  int pool_threads_ = -1;
};

}  // namespace
}  // namespace swarmsense

PYBIND11_MODULE(_core, m) {
  using swarmsense::PyExperiment;
  using swarmsense::PyTrial;
  m.doc() = "swarmsense: evolutionary swarm robotics on MuJoCo (docs/python.md)";
  // bad input: the command line's message (file, line or key, what is allowed)
  py::register_exception<swarmsense::InputError>(m, "InputError", PyExc_ValueError);
  py::class_<PyExperiment>(m, "Experiment")
      .def(py::init<const std::string&, const py::dict&>(), py::arg("config_path"),
           py::arg("overrides") = py::dict(),
           "An experiment from a config file, with key.path overrides")
      .def_static("from_run", &PyExperiment::FromRun, py::arg("run_dir"),
                  py::arg("overrides") = py::dict(),
                  "The experiment of a run folder (its config.yaml)")
      .def_property_readonly(
          "genome_size",
          [](const PyExperiment& x) { return x.experiment().scenario->GenomeLength(); })
      .def_property_readonly(
          "gene_names", [](const PyExperiment& x) { return x.experiment().scenario->GeneRoles(); })
      .def_property_readonly(
          "term_names", [](const PyExperiment& x) { return x.experiment().scenario->TermNames(); })
      .def_property_readonly("conditions", &PyExperiment::Conditions)
      .def_property_readonly("scenario",
                             [](const PyExperiment& x) { return x.experiment().scenario_name; })
      .def_property_readonly("setup",
                             [](const PyExperiment& x) { return x.experiment().scenario->Setup(); })
      .def_property_readonly("seed", [](const PyExperiment& x) { return x.experiment().seed; })
      .def_property_readonly(
          "trial_steps",
          [](const PyExperiment& x) { return x.experiment().scenario->TrialSteps(); })
      .def_property_readonly(
          "population", [](const PyExperiment& x) { return x.experiment().evolution.population; })
      .def_property_readonly("samples",
                             [](const PyExperiment& x) { return x.experiment().evolution.samples; })
      .def("initial_population", &PyExperiment::InitialPopulation,
           "evolve's generation-0 population (the config's algorithm and seed), shape (N, "
           "genome_size)")
      .def("evaluate", &PyExperiment::Evaluate, py::arg("genomes"), py::arg("generation") = 0,
           py::arg("samples") = 0, py::arg("threads") = 0,
           "Generation g's trials of each genome row: fitness (N,), sample_fitness (N, S), "
           "terms (N, S, T), failed (N, S), seeds (S,)")
      .def("post_evaluate", &PyExperiment::PostEvaluateGenome, py::arg("genome"),
           py::arg("samples") = 100, py::arg("threads") = 0,
           "evaluation.csv's columns for `samples` fresh seeds per condition");
  // one trial stepped from Python: what the environments of swarmsense/envs.py drive
  py::class_<PyTrial>(m, "Trial")
      .def(py::init([](py::object experiment, std::optional<uint64_t> seed, int condition,
                       std::optional<py::array_t<double, py::array::c_style | py::array::forcecast>>
                           genome,
                       bool exact, bool trace) {
             const auto& x = experiment.cast<const PyExperiment&>();
             return x.NewTrial(experiment, seed, condition, std::move(genome), exact, trace);
           }),
           py::arg("experiment"), py::arg("seed") = py::none(), py::arg("condition") = 0,
           py::arg("genome") = py::none(), py::arg("exact") = false, py::arg("trace") = false,
           "Trial (seed, condition) of `genome` as `replay --seed S --sample condition` runs it, "
           "its robots acting on outputs given from Python; seed None: replay's default seed")
      .def("reset", &PyTrial::Reset, py::arg("seed") = py::none(),
           "Begins the trial again (with another seed when given); the first step's observations")
      .def("step", &PyTrial::Step, py::arg("outputs"),
           "One control step on outputs of shape (robots, outputs) in [0, 1]: (observations, over)")
      .def("result", &PyTrial::Result, "(fitness, terms, failure) so far, as replay reports them")
      .def("render", &PyTrial::Render, py::arg("width") = 640, py::arg("height") = 480,
           "The episode drawn off screen (OSMesa): a (height, width, 3) uint8 array")
      .def("trace", &PyTrial::Trace,
           "The trace rows so far (trace=True): (steps, len(trace_columns))")
      .def_property_readonly("agents", &PyTrial::Agents)
      .def_property_readonly("observation_names",
                             [](const PyTrial& t) { return t.trial().layout().input_names; })
      .def_property_readonly("action_names",
                             [](const PyTrial& t) { return t.trial().layout().output_names; })
      .def_property_readonly("hidden", [](const PyTrial& t) { return t.trial().layout().hidden; })
      .def_property_readonly("control_dt",
                             [](const PyTrial& t) { return t.trial().layout().control_dt; })
      .def_property_readonly("term_names",
                             [](const PyTrial& t) { return t.scenario().TermNames(); })
      .def_property_readonly("trace_columns",
                             [](const PyTrial& t) { return t.scenario().TraceColumns(); })
      .def_property_readonly(
          "condition_name",
          [](const PyTrial& t) { return t.scenario().ConditionName(t.condition()); })
      .def_property_readonly("seed", &PyTrial::seed)
      .def_property_readonly("condition", &PyTrial::condition)
      .def_property_readonly("step_count", [](const PyTrial& t) { return t.trial().step(); })
      .def_property_readonly("steps", [](const PyTrial& t) { return t.scenario().TrialSteps(); })
      .def_property_readonly("over", [](const PyTrial& t) { return t.trial().over(); });
}
