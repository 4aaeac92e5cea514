#include "src/physics/scene_xml.h"

#include "src/core/files.h"

namespace swarmsense {

std::string SceneSkeletonXml(const std::string& model_name, double timestep, int robots,
                             const std::string& worldbody_xml,
                             const std::string& option_attributes) {
  // MuJoCo's default stack grows with njmax squared: bound it by the solver's need instead
  const long njmax = 100 + 24L * robots, nv = 8L * robots;
  const long nstack = 10 * nv * nv + 200 * njmax + 100 * nv + 10000;
  return "<mujoco model=\"" + model_name +
         "\"><compiler angle=\"radian\"/>"
         "<option timestep=\"" +
         ExactDouble(timestep) + "\" integrator=\"Euler\" " + option_attributes +
         "/>"
         "<size nconmax=\"" +
         std::to_string(20 + 8 * robots) + "\" njmax=\"" + std::to_string(njmax) + "\" nstack=\"" +
         std::to_string(nstack) +
         "\"/>"
         "<visual><global offwidth=\"1280\" offheight=\"720\"/></visual>"
         "<worldbody><light pos=\"0 0 6\" dir=\"0 0 -1\" directional=\"true\"/>" +
         worldbody_xml + "</worldbody></mujoco>";
}

std::string GroundXml(double half, bool water) {
  const std::string size = ExactDouble(half) + " " + ExactDouble(half) + " 0.1";
  return water ? "<geom name=\"water\" class=\"water\" size=\"" + size + "\"/>"
               : "<geom name=\"floor\" class=\"floor\" size=\"" + size + "\"/>";
}

std::string WalledArenaXml(double inner_size, double thickness, double height, bool water) {
  const double half = 0.5 * inner_size, t = 0.5 * thickness;
  const double depth = water ? 0.5 : 0;  // a pool's walls reach below the hulls
  const double h = 0.5 * (height + depth);
  const std::string outer = ExactDouble(half + 2 * t), centre = ExactDouble(half + t);
  const std::string t_s = ExactDouble(t), h_s = ExactDouble(h);
  // one box per side, long enough to close the corners
  auto wall = [&](const char* name, const std::string& x, const std::string& y, bool east_west) {
    const std::string size =
        east_west ? t_s + " " + outer + " " + h_s : outer + " " + t_s + " " + h_s;
    return "<geom name=\"" + std::string(name) + "\" class=\"wall\" pos=\"" + x + " " + y + " " +
           ExactDouble(h - depth) + "\" size=\"" + size + "\"/>";
  };
  return GroundXml(half + 2 * t, water) + wall("wall_east", centre, "0", true) +
         wall("wall_west", "-" + centre, "0", true) + wall("wall_north", "0", centre, false) +
         wall("wall_south", "0", "-" + centre, false);
}

}  // namespace swarmsense
