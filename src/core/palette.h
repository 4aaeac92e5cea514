// The one palette of swarmsense: every colour a picture of a trial uses, in the video
// (renderers/), the viewer (src/record/viewer_page.cc injects kPalette into the page as JSON)
// and the report (report/palette.py is a copy). The models' rgba (models/*.xml) are these
// values; tests/core/palette_test.py checks the copies, the models and the viewer's JSON.
// RGB in 0..1, opaque; how translucent a field of view is drawn is up to each picture.
#pragma once

namespace swarmsense {

// An opaque colour, components in 0..1.
struct Rgb {
  float r, g, b;
};

// the ground and what stands on it
inline constexpr Rgb kFloor = {0.93f, 0.93f, 0.93f};    // arena floor (models/arena.xml)
inline constexpr Rgb kWater = {0.16f, 0.42f, 0.62f};    // aquatic ground (models/arena.xml)
inline constexpr Rgb kWall = {0.35f, 0.35f, 0.40f};     // arena walls and obstacles
inline constexpr Rgb kBackground = {1.0f, 1.0f, 1.0f};  // beyond the floor
// bodies
inline constexpr Rgb kRobot = {0.95f, 0.55f, 0.10f};     // every robot: A, B's predators, C, drones
inline constexpr Rgb kCarrying = {0.05f, 0.05f, 0.05f};  // a robot carrying a resource unit (C)
inline constexpr Rgb kPrey = {0.10f, 0.65f, 0.10f};      // preys: A's markers, B's prey robots
// C's resource cluster: collected, as preys
inline constexpr Rgb kResource = {0.10f, 0.65f, 0.10f};
inline constexpr Rgb kNest = {0.48f, 0.31f, 0.84f};      // C's nest disc
inline constexpr Rgb kIntruder = {0.75f, 0.10f, 0.10f};  // the intruder boat
// overlays
inline constexpr Rgb kTargetSector = {0.10f, 0.35f, 0.95f};  // prey / resource / intruder sensors
inline constexpr Rgb kWallSector = {0.35f, 0.35f, 0.40f};    // wall sensors: the walls' grey
inline constexpr Rgb kRobotSector = {0.60f, 0.25f, 0.80f};   // robot sensors
inline constexpr Rgb kTrail = {0.45f, 0.45f, 0.50f};         // a robot's path
inline constexpr Rgb kLink = {0.00f, 0.60f, 0.55f};          // a message: teal, no body's colour
inline constexpr Rgb kEstimate = {0.90f, 0.00f, 0.75f};      // an estimated target position
inline constexpr Rgb kMemory = {0.55f, 0.35f, 0.00f};        // a remembered place (C)
inline constexpr Rgb kInk = {0.08f, 0.08f, 0.08f};  // rings, heading marks, rims, scale bar
// viewer: the selected robot, an eaten prey
inline constexpr Rgb kHighlight = {0.88f, 0.06f, 0.18f};
// over water (kWater), where grey trails and teal links would not read
inline constexpr Rgb kWaterTrail = {0.92f, 0.95f, 1.00f};     // white wakes
inline constexpr Rgb kWaterLink = {0.30f, 0.95f, 0.40f};      // green
inline constexpr Rgb kThrustForward = {1.00f, 0.90f, 0.00f};  // yellow
inline constexpr Rgb kThrustReverse = {0.80f, 0.30f, 1.00f};  // purple

// A palette entry under its name in the viewer's JSON and report/palette.py (kName's snake case).
struct NamedRgb {
  const char* name;
  Rgb rgb;
};
inline constexpr NamedRgb kPalette[] = {
    {"floor", kFloor},
    {"water", kWater},
    {"wall", kWall},
    {"background", kBackground},
    {"robot", kRobot},
    {"carrying", kCarrying},
    {"prey", kPrey},
    {"resource", kResource},
    {"nest", kNest},
    {"intruder", kIntruder},
    {"target_sector", kTargetSector},
    {"wall_sector", kWallSector},
    {"robot_sector", kRobotSector},
    {"trail", kTrail},
    {"link", kLink},
    {"estimate", kEstimate},
    {"memory", kMemory},
    {"ink", kInk},
    {"highlight", kHighlight},
    {"water_trail", kWaterTrail},
    {"water_link", kWaterLink},
    {"thrust_forward", kThrustForward},
    {"thrust_reverse", kThrustReverse},
};

}  // namespace swarmsense
