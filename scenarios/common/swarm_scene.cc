#include "scenarios/common/swarm_scene.h"

#include "scenarios/common/robot_sites.h"

namespace swarmsense {

void AddSwarmRobot(MjcfComposer& scene, const std::string& model_path, char kind, int index,
                   SceneUse use, const std::function<std::string(const std::string&)>& sites) {
  const std::string prefix = RobotPrefix(kind, index);
  const bool whole = use == SceneUse::kDisplay || index == 0;
  scene.AddInstance(model_path, prefix,
                    whole ? MjcfComposer::Parts::kAll : MjcfComposer::Parts::kPhysicsOnly);
  if (!whole) return;
  const std::string xml = sites(prefix);
  if (!xml.empty()) scene.AppendToBody(prefix + "base", xml);
}

std::vector<DiffDrive> SwarmDrives(const mjModel* m, char kind, int count, Fidelity fidelity,
                                   const std::string& model_path, const Water& water) {
  std::vector<DiffDrive> drives;
  drives.reserve(count);
  for (int i = 0; i < count; ++i)
    drives.emplace_back(m, RobotPrefix(kind, i), fidelity, model_path, water,
                        i == 0 ? nullptr : &drives.front());
  return drives;
}

}  // namespace swarmsense
