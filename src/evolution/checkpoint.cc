#include "src/evolution/checkpoint.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "src/core/files.h"
#include "src/core/input_error.h"

namespace swarmsense {

namespace {

constexpr int kVersion = 2;  // written; versions 1 and 2 are read

uint64_t Fnv1a(const std::string& text) {
  uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  return h;
}

void WriteGenes(std::ostringstream& out, const Genome& genome) {
  out << genome.size();
  for (double gene : genome) out << " " << ExactDouble(gene);
  out << "\n";
}

// Reads whitespace-separated fields, keeping the line of each; fails with path and line.
class FieldReader {
 public:
  FieldReader(const std::string& text, const std::string& path) : text_(text), path_(path) {}

  // The next field; fails at the end of the text.
  std::string Next(const std::string& what) {
    // skip blanks, counting lines
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_])))
      line_ += text_[pos_++] == '\n';
    if (pos_ == text_.size()) Fail("ends before " + what);
    const size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  bool AtEnd() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return pos_ == text_.size();
  }
  void Expect(const std::string& word) {
    if (Next("'" + word + "'") != word) Fail("expected '" + word + "'");
  }
  // An integer in [lo, hi].
  int64_t Integer(const std::string& what, int64_t lo, int64_t hi) {
    const std::string field = Next(what);
    int64_t value = 0;
    const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (error != std::errc() || end != field.data() + field.size())
      Fail(what + " '" + field + "' is not an integer");
    if (value < lo || value > hi)
      Fail(what + " " + field + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) +
           "]");
    return value;
  }
  uint64_t Unsigned(const std::string& what) {
    const std::string field = Next(what);
    uint64_t value = 0;
    const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (error != std::errc() || end != field.data() + field.size())
      Fail(what + " '" + field + "' is not a non-negative integer");
    return value;
  }
  double Double(const std::string& what) {
    // strtod reads back what ExactDouble wrote, including inf and nan
    const std::string field = Next(what);
    char* end = nullptr;
    const double value = std::strtod(field.c_str(), &end);
    if (*end != '\0') Fail("bad number for " + what + ": '" + field + "'");
    return value;
  }
  // A count of items that take at least `chars_each` characters of the rest of the text.
  size_t Count(const std::string& what, size_t chars_each) {
    const auto n = static_cast<size_t>(Integer(what, 0, std::numeric_limits<int32_t>::max()));
    if (n > (text_.size() - pos_) / chars_each)
      Fail(what + " " + std::to_string(n) + " is more than the file holds");
    return n;
  }
  // The `n` (> 0) whole lines after the current one, whose rest must be blank.
  std::string Lines(size_t n, const std::string& what) {
    if (n == 0) Fail("an empty " + what);
    while (pos_ < text_.size() && text_[pos_] != '\n') {
      if (!std::isspace(static_cast<unsigned char>(text_[pos_])))
        Fail("text after the " + what + " count");
      ++pos_;
    }
    if (pos_ == text_.size()) Fail("ends before the " + what);
    ++pos_;
    ++line_;
    // each line up to and with its newline
    const size_t start = pos_;
    for (size_t i = 0; i < n; ++i) {
      const size_t end = text_.find('\n', pos_);
      if (end == std::string::npos) Fail("ends before the " + what);
      pos_ = end + 1;
      ++line_;
    }
    return text_.substr(start, pos_ - start);
  }
  int line() const { return line_; }
  // The checkpoint is damaged.
  [[noreturn]] void Fail(const std::string& what) const {
    throw InputError(path_ + ":" + std::to_string(line_) + ": corrupt checkpoint: " + what);
  }
  // The checkpoint is whole but does not fit the run's config.
  [[noreturn]] void Misfit(const std::string& what, int line) const {
    throw InputError(path_ + ":" + std::to_string(line) + ": " + what);
  }

 private:
  const std::string& text_;
  const std::string& path_;
  size_t pos_ = 0;
  int line_ = 1;
};

// A genome: its gene count (the config's length, any when 0; 0 too when `may_be_empty`), and
// finite genes within the config's limit.
Genome ReadGenome(FieldReader& r, const CheckpointExpected& expected, bool may_be_empty) {
  const size_t n = r.Count("gene count", 2);
  const int length = expected.genome_length;
  if (length > 0 && static_cast<int>(n) != length && !(may_be_empty && n == 0))
    r.Misfit(
        "genome of " + std::to_string(n) + " genes, the config needs " + std::to_string(length),
        r.line());
  Genome genome(n);
  for (double& gene : genome) {
    gene = r.Double("gene");
    if (!std::isfinite(gene)) r.Fail("gene " + ExactDouble(gene) + " is not a finite number");
    if (expected.gene_limit > 0 && std::fabs(gene) > expected.gene_limit)
      r.Misfit("gene " + ExactDouble(gene) + " is outside the config's gene_limit [-" +
                   ExactDouble(expected.gene_limit) + ", " + ExactDouble(expected.gene_limit) + "]",
               r.line());
  }
  return genome;
}

// The body's fields, in the order they were written.
Checkpoint ParseBody(FieldReader& r, const CheckpointExpected& expected) {
  Checkpoint c;
  // header, and whose run it is (version 2)
  r.Expect("swarmsense-checkpoint");
  const int version = static_cast<int>(r.Integer("version", 1, kVersion));
  int seed_line = 0, config_line = 0;
  if (version >= 2) {
    r.Expect("seed");
    c.seed = r.Unsigned("seed");
    seed_line = r.line();
    r.Expect("config");
    c.config_id = r.Next("config fingerprint");
    if (c.config_id == "-") c.config_id.clear();
    config_line = r.line();
  }
  // progress and the best genome
  r.Expect("generations_done");
  c.generations_done =
      static_cast<int>(r.Integer("generations_done", 0, std::numeric_limits<int32_t>::max()));
  if (expected.generations > 0 && c.generations_done > expected.generations)
    r.Misfit(std::to_string(c.generations_done) + " generations done, but the config has only " +
                 std::to_string(expected.generations),
             r.line());
  r.Expect("evaluations");
  c.evaluations = r.Integer("evaluations", 0, std::numeric_limits<int64_t>::max());
  r.Expect("best_fitness");
  c.best_fitness = r.Double("best_fitness");
  r.Expect("best_generation");
  c.best_generation = static_cast<int>(r.Integer("best_generation", -1, c.generations_done - 1));
  r.Expect("best");
  c.best = ReadGenome(r, expected, c.best_generation < 0);
  // one history row per generation done
  r.Expect("history");
  const size_t rows = r.Count("history size", 16);
  if (rows != static_cast<size_t>(c.generations_done))
    r.Fail("history does not match generations_done (" + std::to_string(rows) + " rows, " +
           std::to_string(c.generations_done) + " generations)");
  c.history.resize(rows);
  for (size_t g = 0; g < rows; ++g) {
    GenerationStats& s = c.history[g];
    s.generation = static_cast<int>(r.Integer("generation", g, g));
    s.best = r.Double("best");
    s.mean = r.Double("mean");
    s.worst = r.Double("worst");
    s.sd = r.Double("sd");
    s.evaluations = r.Integer("evaluations", 0, std::numeric_limits<int64_t>::max());
    s.seconds = r.Double("seconds");
    s.failed = static_cast<int>(r.Integer("failed", 0, std::numeric_limits<int32_t>::max()));
  }
  // the population still to be evaluated
  r.Expect("population");
  const size_t genomes = r.Count("population size", 2);
  if (expected.population > 0 && static_cast<int>(genomes) != expected.population)
    r.Misfit("holds " + std::to_string(genomes) + " genomes but the config's population is " +
                 std::to_string(expected.population),
             r.line());
  c.population.resize(genomes);
  for (Genome& genome : c.population) genome = ReadGenome(r, expected, false);
  // the optimizer's state, if it keeps one beyond the population
  if (!r.AtEnd()) {
    r.Expect("optimizer_state");
    c.optimizer_state = r.Lines(r.Count("optimizer state lines", 2), "optimizer state");
    if (!r.AtEnd()) r.Fail("unexpected text after the optimizer state");
  }
  // whose run: the seed, then the config (version 1 does not say)
  if (expected.config_id.empty() || version < 2) return c;
  if (c.seed != expected.seed)
    r.Misfit("checkpoint of a run with seed " + std::to_string(c.seed) + ", but " +
                 expected.config + " has seed " + std::to_string(expected.seed) +
                 ": it is not this run's checkpoint",
             seed_line);
  if (c.config_id != expected.config_id)
    r.Misfit("checkpoint of a run with another config than " + expected.config + " (fingerprint " +
                 (c.config_id.empty() ? "none" : c.config_id) + ", the config's " +
                 expected.config_id + "): it is not this run's checkpoint",
             config_line);
  return c;
}

}  // namespace

Checkpoint ParseCheckpoint(const std::string& text, const std::string& path,
                           const CheckpointExpected& expected) {
  // the checksum covers everything before its own line
  const size_t at = text.rfind("checksum ");
  if (at == std::string::npos) throw InputError(path + ": corrupt checkpoint: no checksum line");
  const std::string body = text.substr(0, at);
  std::string stored = text.substr(at + 9);
  while (!stored.empty() && (stored.back() == '\n' || stored.back() == '\r')) stored.pop_back();
  if (stored != TextFingerprint(body))
    throw InputError(path + ": corrupt checkpoint: checksum mismatch (truncated or edited)");
  FieldReader r(body, path);
  return ParseBody(r, expected);
}

std::string TextFingerprint(const std::string& text) {
  char hex[32];
  std::snprintf(hex, sizeof(hex), "%016" PRIx64, Fnv1a(text));
  return hex;
}

size_t CheckpointBytesBound(const EvolutionConfig& config, int genes, size_t axes) {
  constexpr double kNumberBytes = 25;       // "-0.12345678901234567e-100" and a space
  constexpr double kHistoryRowBytes = 200;  // a generation's statistics
  const double n = genes, population = config.population;
  double numbers = (population + 1) * (n + 1);  // the population and the best genome
  if (config.algorithm == "cmaes") numbers += n * n + 3 * n;
  if (config.algorithm == "sep_cmaes") numbers += 4 * n;
  if (config.algorithm == "openai_es") numbers += 3 * n;
  if (config.algorithm == "map_elites") {
    double cells = 1;
    for (int side : config.map_elites.grid) cells *= side;
    numbers += cells * (2 + axes + n);
  }
  if (config.algorithm == "novelty")
    numbers += double(config.novelty.archive_per_generation) * config.generations * (axes + 1);
  const double bytes = numbers * kNumberBytes + config.generations * kHistoryRowBytes;
  return bytes >= 1e18 ? size_t(1e18) : static_cast<size_t>(bytes);
}

std::string SerializeCheckpoint(const Checkpoint& c) {
  std::ostringstream out;
  out << "swarmsense-checkpoint " << kVersion << "\n";
  out << "seed " << c.seed << "\n";
  out << "config " << (c.config_id.empty() ? "-" : c.config_id) << "\n";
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
  if (!c.optimizer_state.empty()) {
    // its lines verbatim, the last one ended
    std::string state = c.optimizer_state;
    if (state.back() != '\n') state += '\n';
    out << "optimizer_state " << std::count(state.begin(), state.end(), '\n') << "\n" << state;
  }
  const std::string body = out.str();
  return body + "checksum " + TextFingerprint(body) + "\n";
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
