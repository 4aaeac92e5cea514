// "1 robot", "20 robots": a count with its noun in the right number, for messages.
#pragma once

#include <string>

namespace swarmsense {

// `n` and `noun`, with an "s" unless n is 1 (or `plural` when given, e.g. "preys" is regular).
inline std::string Counted(long n, const std::string& noun, const std::string& plural = "") {
  return std::to_string(n) + " " + (n == 1 ? noun : plural.empty() ? noun + "s" : plural);
}

}  // namespace swarmsense
