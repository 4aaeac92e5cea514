// Which of a scenario's network inputs the sensor faults act on (src/faults/trial_faults.h),
// from the inputs' names (Scenario InputNames()):
//   "collective*", "virtual*" (built from messages or memory) and "carrying" (the gripper's
//   own state) are derived: no sensor fault;
//   "eye_*" (a bearing) and "*_units" (a count) are readings: noise, bias and failures;
//   every other input is a proximity sensor, (R - d) / R: the range error too.
#pragma once

#include <string>
#include <vector>

#include "src/faults/trial_faults.h"

namespace swarmsense {

std::vector<InputKind> InputKindsFromNames(const std::vector<std::string>& names);

}  // namespace swarmsense
