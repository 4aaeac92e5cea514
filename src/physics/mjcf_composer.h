// Assembles a scene as MJCF text from a scene skeleton and model files in models/.
//
// MuJoCo 2.2.2 has no scene-editing API (mjSpec) and no prefixing include, so a scene is built
// as XML (tinyxml2) and compiled through the VFS. A model file is a complete MJCF document that
// also loads on its own; AddInstance copies its <default> and <asset> children once per file
// and its worldbody bodies and <actuator>/<sensor>/<contact>/<tendon>/<equality>/<custom>
// sections once per instance, with every element name and name reference prefixed (robot
// "base" of instance "r0_" becomes "r0_base", its numeric "wheel_base" "r0_wheel_base").
// Class, material and mesh names are shared, not prefixed.
#pragma once

#include <memory>
#include <set>
#include <string>

namespace tinyxml2 {
class XMLDocument;
class XMLElement;
}  // namespace tinyxml2

namespace swarmsense {

class MjcfComposer {
 public:
  // `scene_xml` is a <mujoco> document (option, size, visual, assets, worldbody...); `source`
  // names it in error messages. Throws InputError when it does not parse.
  MjcfComposer(const std::string& scene_xml, const std::string& source);
  ~MjcfComposer();
  MjcfComposer(MjcfComposer&&) noexcept;

  // What AddInstance copies of a model's bodies.
  enum class Parts {
    kAll,
    // without decorative geoms: explicitly contype="0" conaffinity="0" mass="0" and named by
    // no other element of the model. They neither collide nor weigh, yet mj_step places every
    // geom each step: a scene's physics needs them on no robot but the one its geometry is
    // read from (the display scene keeps them all).
    kPhysicsOnly,
  };

  // Copies one instance of the model in `model_path` with names prefixed by `prefix`.
  // Throws InputError naming the file when it is missing or not MJCF.
  void AddInstance(const std::string& model_path, const std::string& prefix,
                   Parts parts = Parts::kAll);

  // Parses `element_xml` (one or more elements) and appends it inside the body `body_name`
  // (already prefixed). Throws InputError when the body does not exist.
  void AppendToBody(const std::string& body_name, const std::string& element_xml);

  // The assembled document as text.
  std::string Xml() const;

 private:
  tinyxml2::XMLElement* Section(const char* name);  // top-level section, created if absent
  std::unique_ptr<tinyxml2::XMLDocument> scene_;
  std::set<std::string> files_with_shared_parts_;
  std::string source_;
};

}  // namespace swarmsense
