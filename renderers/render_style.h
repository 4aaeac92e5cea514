// What the renderer draws beside the scene, and how well: the `render:` section of a style
// file (`--style FILE.yaml`), read strictly; the render/snapshot flags override its keys.
//
//   render:
//     quality: fast          # fast: no shadows, reflections or multisampling; nice: all on
//     sectors: true          # each sensor's field of view, with its current range and opening
//     wall_sectors: true     # ... including wall sensors (SceneView::Sector::kind 1)
//     trails: true           # robot paths
//     trail_seconds: 30      # s of path behind each robot; 0 = since the start
//     links: true            # communication links
//     estimates: true        # estimated target positions
//     thrusts: true          # thrust arrows of aquatic drones (SceneView::thrusts)
//     text: true             # a line with step, time, fitness and the scenario's caption
//
// Run configs (config.yaml) never hold these keys: LoadExperiment rejects unknown keys.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace swarmsense {

struct RenderStyle {
  bool nice = false;  // shadows, reflections, 4x multisampling
  bool sectors = true;
  bool wall_sectors = true;
  bool trails = true;
  double trail_seconds = 30;  // s; 0 = whole trial
  bool links = true;
  bool estimates = true;
  bool thrusts = true;
  bool text = true;
};

// Reads the `render:` map of `root` (absent: all defaults); `file` names it in messages.
// Throws InputError naming the file, line and key on an unknown key or a bad value.
RenderStyle ReadRenderStyle(const YAML::Node& root, const std::string& file);

// Reads a style file from disk; throws InputError when it is missing or bad.
RenderStyle LoadRenderStyle(const std::string& path);

}  // namespace swarmsense
