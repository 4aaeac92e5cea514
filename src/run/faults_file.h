// A faults file: a YAML file holding only a `faults:` section (configs/faults/example.yaml),
// merged over a run's config by `evaluate --faults FILE`, `replay --faults FILE`,
// `robustness --faults FILE` and a campaign setup's `faults: FILE`.
#pragma once

#include <string>

#include "src/run/experiment_config.h"

namespace swarmsense {

// The file's faults as "faults.<section>.<key>" = value overrides. The file is checked first
// on its own (src/faults/fault_config.h): InputError naming the file, its line and the key for
// an unknown key, a value out of range, or anything beside `faults:`.
ConfigOverrides ReadFaultsFile(const std::string& path);

}  // namespace swarmsense
