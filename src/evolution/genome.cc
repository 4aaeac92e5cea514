#include "src/evolution/genome.h"

#include <cmath>
#include <sstream>

#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/core/quoted_value.h"

namespace swarmsense {

std::string FormatGenomeFile(const GenomeFile& file, const std::vector<std::string>& roles) {
  std::ostringstream out;
  out << "# swarmsense genome\n";
  for (const auto& [key, value] : file.header)
    if (key != "genes") out << key << ": " << value << "\n";
  out << "genes: " << file.genes.size() << "\n";
  for (size_t i = 0; i < file.genes.size(); ++i) {
    out << i << " " << ExactDouble(file.genes[i]);
    if (i < roles.size()) out << "  # " << roles[i];
    out << "\n";
  }
  return out.str();
}

static std::string Trim(const std::string& s) {
  const size_t begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  return s.substr(begin, s.find_last_not_of(" \t\r") - begin + 1);
}

GenomeFile ParseGenomeFile(const std::string& text, const std::string& path, double limit) {
  GenomeFile file;
  std::istringstream in(text);
  long expected = -1;
  int line_no = 0;
  auto fail = [&](const std::string& what) -> void {
    throw InputError(path + ":" + std::to_string(line_no) + ": not a valid genome file: " + what);
  };
  for (std::string raw; std::getline(in, raw);) {
    ++line_no;
    const std::string line = Trim(raw.substr(0, raw.find('#')));
    if (line.empty()) continue;
    if (expected < 0) {
      // header: "key: value" up to "genes: N"
      const size_t colon = line.find(':');
      if (colon == std::string::npos)
        fail("expected 'key: value' or 'genes: N', got " + QuotedValue(line));
      const std::string key = Trim(line.substr(0, colon)), value = Trim(line.substr(colon + 1));
      if (key != "genes") {
        file.header[key] = value;
        continue;
      }
      char* end = nullptr;
      expected = std::strtol(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || expected <= 0)
        fail("bad gene count " + QuotedValue(value));
      continue;
    }
    // gene lines: "index value"
    std::istringstream fields(line);
    long index;
    std::string value_text, rest;
    if (!(fields >> index >> value_text) || (fields >> rest))
      fail("expected 'index value', got " + QuotedValue(line));
    if (index != static_cast<long>(file.genes.size()))
      fail("gene index " + std::to_string(index) + " where " + std::to_string(file.genes.size()) +
           " was expected");
    char* end = nullptr;
    const double value = std::strtod(value_text.c_str(), &end);
    if (*end != '\0' || !std::isfinite(value))
      fail("gene value " + QuotedValue(value_text) + " is not a number");
    if (std::fabs(value) > limit)
      fail("gene " + std::to_string(index) + " = " + value_text + " is outside [-" +
           ExactDouble(limit) + ", " + ExactDouble(limit) + "]");
    file.genes.push_back(value);
  }
  ++line_no;
  if (expected < 0) fail("no 'genes: N' line");
  if (static_cast<long>(file.genes.size()) != expected)
    fail("it announces " + std::to_string(expected) + " genes but holds " +
         std::to_string(file.genes.size()));
  return file;
}

GenomeFile LoadGenomeFile(const std::string& path, double limit) {
  return ParseGenomeFile(ReadFileOrThrow(path, "genome file"), path, limit);
}

}  // namespace swarmsense
