// Bad user input: a YAML key, a CLI flag, an MJCF file, a genome or checkpoint.
//
// Thrown before any work starts; its message names the file, the line or key, and what is
// allowed. The CLI prints it and exits with code 2. Programmer errors abort instead.
#pragma once

#include <stdexcept>
#include <string>

namespace swarmsense {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace swarmsense
