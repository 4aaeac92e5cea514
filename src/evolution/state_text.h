// The text form of an optimizer's state inside the checkpoint: one line per named field,
//
//   sigma 1 2.5
//   mean 3 0.1 -0.25 1e-07
//
// i.e. "name count value..." with values written so that they read back bit-exact. A reader
// takes the fields back in the order they were written and names the checkpoint and the field
// when one is missing, has another count, or holds a non-number.
#pragma once

#include <cstddef>
#include <span>
#include <sstream>
#include <string>
#include <vector>

namespace swarmsense {

class StateWriter {
 public:
  // Appends the line "name count values...".
  void Values(const std::string& name, std::span<const double> values);
  void Value(const std::string& name, double value) { Values(name, {&value, 1}); }
  std::string Text() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

class StateReader {
 public:
  // `where` names the checkpoint in messages.
  StateReader(const std::string& text, std::string where);
  // The next field, which must be `name` with exactly `count` finite values.
  std::vector<double> Values(const std::string& name, size_t count);
  double Value(const std::string& name) { return Values(name, 1)[0]; }
  // Fails unless every field was read.
  void Finish() const;
  // The state is damaged.
  [[noreturn]] void Fail(const std::string& what) const;

 private:
  std::vector<std::string> lines_;
  std::string where_;
  size_t next_ = 0;
};

}  // namespace swarmsense
