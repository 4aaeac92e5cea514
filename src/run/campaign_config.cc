#include "src/run/campaign_config.h"

#include <cctype>
#include <optional>

#include "src/config/config_node.h"
#include "src/config/frame_size.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/core/quoted_value.h"
#include "src/run/faults_file.h"

namespace swarmsense {

namespace {

// Keys the campaign itself sets on every run.
bool CampaignOwnsKey(const std::string& key) { return key == "seed" || key == "threads"; }

// True for a name that is safe as a folder name: [A-Za-z0-9_-]+.
bool IsFolderName(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

// Reads an `overrides:` map of "dotted.key: value" pairs, a value a single one or a list
// (`evolution.grid: [3, 3]`; any key: the experiment config checks them) and appends them to
// `out`.
void ReadOverrides(ConfigNode& parent, const YAML::Node& raw_parent, ConfigOverrides* out) {
  ConfigNode node = parent.Child("overrides");
  const YAML::Node raw = raw_parent["overrides"];
  if (!raw || raw.IsNull()) return;
  for (const auto& entry : raw) {
    const std::string key = entry.first.Scalar();
    const std::string value = node.ValueText(key);
    if (CampaignOwnsKey(key))
      throw InputError(node.Where(key) +
                       ": is set by the campaign (seed: and --threads), "
                       "not by overrides");
    const std::string where = node.Where(key);
    out->push_back({key, value, where.substr(0, where.find(": "))});
  }
}

// The `video:` map.
CampaignVideo ReadVideo(ConfigNode video) {
  CampaignVideo v;
  v.seconds = video.Number("seconds", v.seconds, 0, 1e6);
  v.speed = video.Number("speed", v.speed, 1e-3, 1e6);
  v.fps = static_cast<int>(video.Integer("fps", v.fps, 1, 240));
  const std::string size = video.Text("size", "auto");
  if (size == "auto") {
    v.width = v.height = 0;  // from the trial's frame (src/cli/campaign_commands.cc)
    return v;
  }
  const std::optional<FrameSize> frame = ParseFrameSize(size);
  if (!frame)
    throw InputError(video.Where("size") + ": must be " + FrameSizeRule() + " or auto, got " +
                     QuotedValue(size));
  v.width = frame->width;
  v.height = frame->height;
  return v;
}

// One entry of `setups:`.
CampaignSetup ReadSetup(ConfigNode& setups, const YAML::Node& raw_setups, const std::string& name,
                        const ConfigOverrides& shared) {
  if (!IsFolderName(name))
    throw InputError(setups.Where(name) +
                     ": a setup name may hold only letters, digits, '_' "
                     "and '-' (it names a folder)");
  ConfigNode node = setups.Child(name);
  CampaignSetup setup;
  setup.name = name;
  const std::string config = node.Text("config", "");
  if (config.empty()) throw InputError(node.Where("config") + ": is required (a config file)");
  setup.config_given = config;
  setup.config = ResolveDataPath(config);
  setup.overrides = shared;
  // a faults file (src/run/faults_file.h), then the setup's own overrides on top
  const std::string faults = node.OptionalText("faults").value_or("");
  if (!faults.empty()) {
    const ConfigOverrides merged = ReadFaultsFile(ResolveDataPath(faults));
    setup.overrides.insert(setup.overrides.end(), merged.begin(), merged.end());
  }
  ReadOverrides(node, raw_setups[name], &setup.overrides);
  return setup;
}

}  // namespace

uint64_t CampaignRunSeed(const Campaign& campaign, int run) {
  return campaign.seed + static_cast<uint64_t>(run - 1);
}

Campaign LoadCampaign(const std::string& path) {
  const YAML::Node raw = ReadYamlFile(path, "campaign file");
  ConfigNode root(raw, path);
  Campaign c;
  c.source = path;
  // scale of the campaign
  c.seed = static_cast<uint64_t>(root.Integer("seed", 1, 0, int64_t{1} << 62));
  c.runs = static_cast<int>(root.Integer("runs", 1, 1, 100000));
  c.samples = static_cast<int>(root.Integer("samples", 100, 1, 1000000));
  ConfigOverrides shared;
  ReadOverrides(root, raw, &shared);
  // the setups, in file order
  ConfigNode setups = root.Child("setups");
  const YAML::Node raw_setups = raw["setups"];
  if (!raw_setups || !raw_setups.IsMap() || raw_setups.size() == 0)
    throw InputError(root.Where("setups") +
                     ": is required: a map of setup name -> {config, "
                     "overrides}");
  for (const auto& entry : raw_setups)
    c.setups.push_back(ReadSetup(setups, raw_setups, entry.first.Scalar(), shared));
  c.video = ReadVideo(root.Child("video"));
  c.slurm = ReadSlurmSection(root.Child("slurm"));
  root.Finish();
  // where the runs go is not what they are: a campaign folder records the rest
  c.effective = root.Effective();
  c.effective.remove("slurm");
  return c;
}

}  // namespace swarmsense
