// JSON text of strings, numbers and lists, for the files and pages swarmsense writes for other
// programs (the viewer page's data, `swarmsense scenarios --json`).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "src/core/files.h"

namespace swarmsense {

// JSON text of a string (quotes, backslashes, control characters and "</" escaped).
inline std::string Json(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\')
      out += '\\', out += c;
    else if (c == '/')
      out += "\\/";
    else if (static_cast<unsigned char>(c) < 0x20)
      out += ' ';
    else
      out += c;
  }
  return out + "\"";
}

// A number as its shortest exact decimal (ExactDouble); null when not finite.
inline std::string Json(double value) { return std::isfinite(value) ? ExactDouble(value) : "null"; }

// A list: [a,b,...].
template <typename T>
std::string Json(const std::vector<T>& values) {
  std::string out = "[";
  for (size_t i = 0; i < values.size(); ++i) out += (i ? "," : "") + Json(values[i]);
  return out + "]";
}

}  // namespace swarmsense
