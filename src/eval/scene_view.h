// What a renderer draws of an episode, as plain data: scenarios fill it, renderers/ read it,
// and nothing here depends on GL. Positions are world-frame metres, angles radians.
#pragma once

#include <string>
#include <vector>

#include "src/core/pose2.h"

namespace swarmsense {

struct SceneView {
  // A sensor's field of view at this step: a circular sector.
  struct Sector {
    Vec2 origin = Vec2::Zero();
    double direction = 0;  // axis, world frame
    double range = 0;      // m
    double opening = 0;    // full opening angle
    int kind = 0;          // 0 target sensor (prey, resource), 1 wall sensor, 2 robot sensor
  };
  // Where a display-model mocap body (a task object: prey, resource) sits at this step.
  struct Marker {
    int mocap = 0;  // mocap index in the display model
    Vec2 position = Vec2::Zero();
    bool visible = true;
    // 1: a sensor's pick this step (detected), 2: the closest of those (the target); 0: none
    int highlight = 0;
  };
  // A message exchanged at this step.
  struct Link {
    Vec2 from = Vec2::Zero(), to = Vec2::Zero();
  };
  // A thruster's push at this step (aquatic fidelity), drawn as an arrow from the thruster.
  struct Thrust {
    Vec2 origin = Vec2::Zero();  // the thruster, world frame
    double z = 0;                // its height, m
    double direction = 0;        // the push's direction, world frame
    double fraction = 0;         // thrust / maximal thrust, in [-1, 1]
  };

  // A named place written on the picture, e.g. "nest" or "cluster: 12 units".
  struct Label {
    Vec2 position = Vec2::Zero();
    std::string text;
  };

  std::vector<Sector> sectors;
  std::vector<Marker> markers;
  std::vector<Link> links;
  std::vector<Thrust> thrusts;
  std::vector<Vec2> estimates;              // estimated target positions (collective sensors)
  std::vector<Vec2> robots;                 // robot centres (trails, framing)
  std::vector<int> carrying;                // indices into `robots` of robots carrying something
  Vec2 frame_center = Vec2::Zero();         // the region a top-down view should show
  Vec2 frame_half_extent = Vec2(1.0, 1.0);  // m
  double time = 0;                          // s
  double fitness = 0;                       // so far
  std::string caption;  // scenario-specific text, e.g. "range 1.95 m  opening 45 deg"
  std::vector<Label> labels;
  // the legend's name for the task objects (markers, or the bodies that are not robots:
  // experiment B's preys); "" = none in the legend
  std::string target_name = "prey";
  // the legend's name for the sensors of each Sector::kind, e.g. "eyes 0.8 m"
  std::string sector_names[3] = {"sensors", "wall sensors", "robot sensors"};
};

}  // namespace swarmsense
