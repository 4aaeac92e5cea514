#include "renderers/render_style.h"

#include "src/config/config_node.h"
#include "src/core/files.h"

namespace swarmsense {

RenderStyle ReadRenderStyle(const YAML::Node& root, const std::string& file) {
  ConfigNode top(root, file);
  ConfigNode render = top.Child("render");
  RenderStyle style;
  style.nice = render.Choice("quality", "fast", {"fast", "nice"}) == "nice";
  style.sectors = render.Flag("sectors", style.sectors);
  style.wall_sectors = render.Flag("wall_sectors", style.wall_sectors);
  style.trails = render.Flag("trails", style.trails);
  style.trail_seconds = render.Number("trail_seconds", style.trail_seconds, 0, 1e9);
  style.links = render.Flag("links", style.links);
  style.estimates = render.Flag("estimates", style.estimates);
  style.thrusts = render.Flag("thrusts", style.thrusts);
  style.text = render.Flag("text", style.text);
  // anything else in the file is a mistake
  top.Finish();
  return style;
}

RenderStyle LoadRenderStyle(const std::string& path) {
  return ReadRenderStyle(ReadYamlFile(path, "style file"), path);
}

}  // namespace swarmsense
