#include "scenarios/common/fault_inputs.h"

namespace swarmsense {

static bool StartsWith(const std::string& text, const std::string& prefix) {
  return text.rfind(prefix, 0) == 0;
}

static bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::vector<InputKind> InputKindsFromNames(const std::vector<std::string>& names) {
  std::vector<InputKind> kinds;
  for (const std::string& name : names) {
    if (StartsWith(name, "collective") || StartsWith(name, "virtual") || name == "carrying")
      kinds.push_back(InputKind::kDerived);
    else if (StartsWith(name, "eye_") || EndsWith(name, "_units"))
      kinds.push_back(InputKind::kReading);
    else
      kinds.push_back(InputKind::kProximity);
  }
  return kinds;
}

}  // namespace swarmsense
