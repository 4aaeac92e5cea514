#include "src/evolution/state_text.h"

#include <cmath>
#include <cstdlib>

#include "src/core/files.h"
#include "src/core/input_error.h"

namespace swarmsense {

void StateWriter::Values(const std::string& name, std::span<const double> values) {
  out_ << name << " " << values.size();
  for (double v : values) out_ << " " << ExactDouble(v);
  out_ << "\n";
}

StateReader::StateReader(const std::string& text, std::string where) : where_(std::move(where)) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines_.push_back(line);
}

std::vector<double> StateReader::Values(const std::string& name, size_t count) {
  if (next_ == lines_.size()) Fail("ends before '" + name + "'");
  std::istringstream line(lines_[next_++]);
  // the name, the count, then the values
  std::string got;
  size_t n = 0;
  line >> got;
  if (got != name) Fail("expected '" + name + "', found '" + got + "'");
  if (!(line >> n) || n != count)
    Fail("'" + name + "' must hold " + std::to_string(count) + " values");
  std::vector<double> values(count);
  for (double& v : values) {
    std::string field;
    if (!(line >> field))
      Fail("'" + name + "' holds fewer than " + std::to_string(count) + " values");
    char* end = nullptr;
    v = std::strtod(field.c_str(), &end);
    if (*end != '\0' || !std::isfinite(v)) Fail("'" + name + "' holds '" + field + "'");
  }
  std::string rest;
  if (line >> rest) Fail("'" + name + "' holds more than " + std::to_string(count) + " values");
  return values;
}

void StateReader::Finish() const {
  if (next_ != lines_.size()) Fail("unexpected line '" + lines_[next_].substr(0, 40) + "'");
}

void StateReader::Fail(const std::string& what) const {
  throw InputError(where_ + ": corrupt checkpoint: optimizer state line " + std::to_string(next_) +
                   ": " + what);
}

}  // namespace swarmsense
