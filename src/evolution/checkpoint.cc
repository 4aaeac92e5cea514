#include "src/evolution/checkpoint.h"

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "src/core/files.h"
#include "src/core/input_error.h"

namespace swarmsense {

static uint64_t Fnv1a(const std::string& text) {
  uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  return h;
}

static void WriteGenes(std::ostringstream& out, const Genome& genome) {
  out << genome.size();
  for (double gene : genome) out << " " << ExactDouble(gene);
  out << "\n";
}

std::string SerializeCheckpoint(const Checkpoint& c) {
  std::ostringstream out;
  out << "swarmsense-checkpoint 1\n";
  out << "generations_done " << c.generations_done << "\n";
  out << "evaluations " << c.evaluations << "\n";
  out << "best_fitness " << ExactDouble(c.best_fitness) << "\n";
  out << "best_generation " << c.best_generation << "\n";
  out << "best ";
  WriteGenes(out, c.best);
  out << "history " << c.history.size() << "\n";
  for (const GenerationStats& s : c.history)
    out << s.generation << " " << ExactDouble(s.best) << " " << ExactDouble(s.mean) << " "
        << ExactDouble(s.worst) << " " << ExactDouble(s.sd) << " " << s.evaluations << " "
        << ExactDouble(s.seconds) << " " << s.failed << "\n";
  out << "population " << c.population.size() << "\n";
  for (const Genome& genome : c.population) WriteGenes(out, genome);
  const std::string body = out.str();
  char checksum[32];
  std::snprintf(checksum, sizeof(checksum), "%016" PRIx64, Fnv1a(body));
  return body + "checksum " + checksum + "\n";
}

namespace {

// Reads whitespace-separated fields, failing with the checkpoint's path.
class FieldReader {
 public:
  FieldReader(const std::string& text, const std::string& path) : in_(text), path_(path) {}
  void Expect(const std::string& word) {
    std::string got;
    if (!(in_ >> got) || got != word) Fail("expected '" + word + "'");
  }
  template <typename T>
  T Read(const char* what) {
    T value{};
    if (!(in_ >> value)) Fail(std::string("cannot read ") + what);
    return value;
  }
  double ReadDouble(const char* what) {
    // strtod reads back what ExactDouble wrote, including inf and nan
    const std::string text = Read<std::string>(what);
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (*end != '\0') Fail(std::string("bad number for ") + what);
    return value;
  }
  Genome ReadGenome() {
    const size_t n = Read<size_t>("gene count");
    if (n > 1000000) Fail("implausible gene count");
    Genome genome(n);
    for (double& gene : genome) gene = ReadDouble("gene");
    return genome;
  }
  [[noreturn]] void Fail(const std::string& what) {
    throw InputError(path_ + ": corrupt checkpoint: " + what);
  }

 private:
  std::istringstream in_;
  std::string path_;
};

}  // namespace

Checkpoint ParseCheckpoint(const std::string& text, const std::string& path) {
  // the checksum covers everything before its own line
  const size_t at = text.rfind("checksum ");
  if (at == std::string::npos) throw InputError(path + ": corrupt checkpoint: no checksum line");
  const std::string body = text.substr(0, at);
  char expected[32];
  std::snprintf(expected, sizeof(expected), "%016" PRIx64, Fnv1a(body));
  std::string stored = text.substr(at + 9);
  while (!stored.empty() && (stored.back() == '\n' || stored.back() == '\r')) stored.pop_back();
  if (stored != expected)
    throw InputError(path + ": corrupt checkpoint: checksum mismatch (truncated or edited)");
  // the fields, in the order they were written
  FieldReader r(body, path);
  Checkpoint c;
  r.Expect("swarmsense-checkpoint");
  if (r.Read<int>("version") != 1) r.Fail("unknown version");
  r.Expect("generations_done");
  c.generations_done = r.Read<int>("generations_done");
  r.Expect("evaluations");
  c.evaluations = r.Read<int64_t>("evaluations");
  r.Expect("best_fitness");
  c.best_fitness = r.ReadDouble("best_fitness");
  r.Expect("best_generation");
  c.best_generation = r.Read<int>("best_generation");
  r.Expect("best");
  c.best = r.ReadGenome();
  r.Expect("history");
  c.history.resize(r.Read<size_t>("history size"));
  for (GenerationStats& s : c.history) {
    s.generation = r.Read<int>("generation");
    s.best = r.ReadDouble("best");
    s.mean = r.ReadDouble("mean");
    s.worst = r.ReadDouble("worst");
    s.sd = r.ReadDouble("sd");
    s.evaluations = r.Read<int64_t>("evaluations");
    s.seconds = r.ReadDouble("seconds");
    s.failed = r.Read<int>("failed");
  }
  r.Expect("population");
  c.population.resize(r.Read<size_t>("population size"));
  for (Genome& genome : c.population) genome = r.ReadGenome();
  if (static_cast<int>(c.history.size()) != c.generations_done)
    r.Fail("history does not match generations_done");
  return c;
}

std::string GenerationsCsv(const std::vector<GenerationStats>& history) {
  std::ostringstream out;
  out << "generation,best,mean,worst,sd,evaluations,failed,seconds\n";
  for (const GenerationStats& s : history) {
    char seconds[32];
    std::snprintf(seconds, sizeof(seconds), "%.3f", s.seconds);
    out << s.generation << "," << ExactDouble(s.best) << "," << ExactDouble(s.mean) << ","
        << ExactDouble(s.worst) << "," << ExactDouble(s.sd) << "," << s.evaluations << ","
        << s.failed << "," << seconds << "\n";
  }
  return out.str();
}

}  // namespace swarmsense
