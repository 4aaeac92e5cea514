#include "src/run/faults_file.h"

#include "src/config/config_node.h"
#include "src/core/input_error.h"
#include "src/faults/fault_config.h"

namespace swarmsense {

// Appends every scalar under `node` as "prefix.key" = value.
static void Flatten(const YAML::Node& node, const std::string& prefix, ConfigOverrides* out) {
  for (const auto& entry : node) {
    const std::string key = prefix + "." + entry.first.Scalar();
    if (entry.second.IsMap()) {
      Flatten(entry.second, key, out);
    } else if (entry.second.IsScalar()) {
      out->push_back({key, entry.second.Scalar()});
    }
  }
}

ConfigOverrides ReadFaultsFile(const std::string& path) {
  YAML::Node document = ReadYamlFile(path, "faults file");
  if (!document || document.IsNull() || !document.IsMap() || !document["faults"])
    throw InputError(path +
                     ": a faults file holds a `faults:` section (configs/faults/example.yaml)");
  // every key checked here, against this file's lines
  ConfigNode root(document, path);
  ReadFaults(root, 0.05);
  root.Finish();
  ConfigOverrides overrides;
  if (document["faults"].IsMap()) Flatten(document["faults"], "faults", &overrides);
  return overrides;
}

}  // namespace swarmsense
