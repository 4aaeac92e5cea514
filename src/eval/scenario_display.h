// Drawing a task's episodes: the part of the Scenario contract (src/eval/scenario.h) that
// `swarmsense scene`, the renderers and the viewer use.
#pragma once

#include <string>

#include "src/eval/scenario_stepping.h"
#include "src/eval/scene_view.h"

struct mjModel_;
typedef struct mjModel_ mjModel;
struct mjData_;
typedef struct mjData_ mjData;

namespace swarmsense {

class ScenarioDisplay {
 public:
  virtual ~ScenarioDisplay() = default;

  // The display scene of a condition as MJCF (`swarmsense scene`, renderers): its physics
  // scene plus task objects as mocap bodies, so an episode's qpos and qvel apply unchanged.
  virtual std::string SceneXml(int condition) const = 0;
  std::string SceneXml() const { return SceneXml(0); }
  // The episode's MuJoCo model (its condition's) and state.
  virtual const mjModel* PhysicsModel(const Episode& episode) const = 0;
  virtual const mjData* PhysicsState(const Episode& episode) const = 0;
  // What to draw of the episode at its current step.
  virtual void View(const Episode& episode, SceneView* view) const = 0;
};

}  // namespace swarmsense
