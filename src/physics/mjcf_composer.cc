#include "src/physics/mjcf_composer.h"

#include <tinyxml2.h>

#include <cstring>
#include <filesystem>
#include <functional>

#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/physics/mujoco_runtime.h"

namespace swarmsense {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

// Attributes that hold an element's own name or a reference to a named element.
static const char* const kNameAttributes[] = {
    "name",    "joint",   "joint1", "joint2",   "jointinparent", "body",      "body1",
    "body2",   "site",    "geom",   "geom1",    "geom2",         "tendon",    "tendon1",
    "tendon2", "objname", "target", "actuator", "cranksite",     "slidersite"};

// Sections copied once per instance (they name the instance's elements).
static const char* const kInstanceSections[] = {"actuator", "sensor",   "contact",
                                                "tendon",   "equality", "custom"};
// Sections copied once per model file (shared classes and assets).
static const char* const kSharedSections[] = {"default", "asset"};

static void PrefixNames(XMLElement* element, const std::string& prefix) {
  for (const char* attribute : kNameAttributes)
    if (const char* value = element->Attribute(attribute))
      element->SetAttribute(attribute, (prefix + value).c_str());
  for (XMLElement* child = element->FirstChildElement(); child; child = child->NextSiblingElement())
    PrefixNames(child, prefix);
}

// Throws InputError unless a model file is what AddInstance can copy faithfully: no <include>
// (it would not be followed), every file it names (meshes, textures) a regular file of bounded
// size, and the file compiles on its own without a MuJoCo warning (unknown elements, a NaN).
static void CheckModelFile(const XMLDocument& model, const std::string& path) {
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  std::function<void(const XMLElement*)> visit = [&](const XMLElement* e) {
    const std::string where = path + ":" + std::to_string(e->GetLineNum());
    if (std::strcmp(e->Name(), "include") == 0)
      throw InputError(where +
                       ": <include> is not supported in a model file (only the file's "
                       "own elements are copied into a scene); put them in the file");
    if (const char* file = e->Attribute("file")) {
      const std::filesystem::path named =
          file[0] == '/' ? std::filesystem::path(file) : folder / file;
      if (PathExists(named.string())) {
        try {
          RequireRegularFile(named.string(), "file of <" + std::string(e->Name()) + ">",
                             kMaxModelFileBytes);
        } catch (const InputError& error) {
          throw InputError(where + ": " + error.what());
        }
      }
    }
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) visit(c);
  };
  visit(model.RootElement());
  LoadMjcfFile(path);
}

MjcfComposer::MjcfComposer(const std::string& scene_xml, const std::string& source)
    : scene_(std::make_unique<XMLDocument>()), source_(source) {
  if (scene_->Parse(scene_xml.c_str(), scene_xml.size()) != tinyxml2::XML_SUCCESS ||
      !scene_->FirstChildElement("mujoco"))
    throw InputError(source +
                     ": scene is not an MJCF document: " + std::string(scene_->ErrorStr()));
}

MjcfComposer::~MjcfComposer() = default;
MjcfComposer::MjcfComposer(MjcfComposer&&) noexcept = default;

XMLElement* MjcfComposer::Section(const char* name) {
  XMLElement* root = scene_->FirstChildElement("mujoco");
  if (XMLElement* section = root->FirstChildElement(name)) return section;
  // defaults and assets go just before the first worldbody (after compiler and options)
  XMLElement* section = scene_->NewElement(name);
  XMLElement* worldbody = root->FirstChildElement("worldbody");
  const bool early = std::strcmp(name, "default") == 0 || std::strcmp(name, "asset") == 0;
  if (early && worldbody && worldbody->PreviousSibling())
    root->InsertAfterChild(worldbody->PreviousSibling(), section);
  else if (early)
    root->InsertFirstChild(section);
  else
    root->InsertEndChild(section);
  return section;
}

// The names that the model's instance sections (actuators, sensors, contact pairs...) refer to.
static std::set<std::string> ReferencedNames(const XMLElement* root) {
  std::set<std::string> names;
  std::function<void(const XMLElement*)> visit = [&](const XMLElement* e) {
    for (const char* attribute : kNameAttributes)
      if (const char* value = e->Attribute(attribute); value && std::strcmp(attribute, "name") != 0)
        names.insert(value);
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) visit(c);
  };
  for (const char* name : kInstanceSections)
    for (const XMLElement* s = root->FirstChildElement(name); s; s = s->NextSiblingElement(name))
      visit(s);
  return names;
}

static bool AttributeIs(const XMLElement* e, const char* attribute, const char* value) {
  const char* v = e->Attribute(attribute);
  return v && std::strcmp(v, value) == 0;
}

// Removes, in `body` and the bodies inside it, every geom that neither collides nor weighs
// (explicit contype, conaffinity and mass of 0) and that no other element names.
static void RemoveDecorativeGeoms(XMLElement* body, const std::set<std::string>& referenced) {
  for (XMLElement* c = body->FirstChildElement(); c;) {
    XMLElement* next = c->NextSiblingElement();
    const char* name = c->Attribute("name");
    if (std::strcmp(c->Name(), "geom") == 0 && AttributeIs(c, "contype", "0") &&
        AttributeIs(c, "conaffinity", "0") && AttributeIs(c, "mass", "0") &&
        !(name && referenced.count(name)))
      body->DeleteChild(c);
    else if (std::strcmp(c->Name(), "body") == 0)
      RemoveDecorativeGeoms(c, referenced);
    c = next;
  }
}

void MjcfComposer::AddInstance(const std::string& model_path, const std::string& prefix,
                               Parts parts) {
  // the model file must be an MJCF document of its own
  XMLDocument model;
  const std::string text = ReadFileOrThrow(model_path, "MJCF model", kMaxModelFileBytes);
  if (model.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
    throw InputError(model_path + ":" + std::to_string(model.ErrorLineNum()) +
                     ": not valid XML: " + model.ErrorStr());
  const XMLElement* root = model.FirstChildElement("mujoco");
  if (!root) throw InputError(model_path + ": not an MJCF model (no <mujoco> root element)");
  // checked, and its shared parts copied, once per file
  if (files_with_shared_parts_.insert(model_path).second) {
    CheckModelFile(model, model_path);
    for (const char* name : kSharedSections)
      for (const XMLElement* s = root->FirstChildElement(name); s; s = s->NextSiblingElement(name))
        for (const XMLElement* c = s->FirstChildElement(); c; c = c->NextSiblingElement())
          Section(name)->InsertEndChild(c->DeepClone(scene_.get()));
  }
  // bodies of the worldbody (without decorations, if asked), then the sections that refer to them
  const std::set<std::string> referenced =
      parts == Parts::kPhysicsOnly ? ReferencedNames(root) : std::set<std::string>();
  for (const XMLElement* wb = root->FirstChildElement("worldbody"); wb;
       wb = wb->NextSiblingElement("worldbody"))
    for (const XMLElement* body = wb->FirstChildElement("body"); body;
         body = body->NextSiblingElement("body")) {
      XMLElement* copy = body->DeepClone(scene_.get())->ToElement();
      if (parts == Parts::kPhysicsOnly) RemoveDecorativeGeoms(copy, referenced);
      PrefixNames(copy, prefix);
      Section("worldbody")->InsertEndChild(copy);
    }
  for (const char* name : kInstanceSections)
    for (const XMLElement* s = root->FirstChildElement(name); s; s = s->NextSiblingElement(name))
      for (const XMLElement* c = s->FirstChildElement(); c; c = c->NextSiblingElement()) {
        XMLElement* copy = c->DeepClone(scene_.get())->ToElement();
        PrefixNames(copy, prefix);
        Section(name)->InsertEndChild(copy);
      }
}

void MjcfComposer::AppendToBody(const std::string& body_name, const std::string& element_xml) {
  // find the body anywhere in the worldbody tree
  std::function<XMLElement*(XMLElement*)> find = [&](XMLElement* e) -> XMLElement* {
    for (XMLElement* c = e->FirstChildElement("body"); c; c = c->NextSiblingElement("body")) {
      const char* name = c->Attribute("name");
      if (name && body_name == name) return c;
      if (XMLElement* found = find(c)) return found;
    }
    return nullptr;
  };
  XMLElement* body = find(Section("worldbody"));
  if (!body) throw InputError(source_ + ": no body named '" + body_name + "' in the scene");
  XMLDocument fragment;
  const std::string wrapped = "<fragment>" + element_xml + "</fragment>";
  if (fragment.Parse(wrapped.c_str(), wrapped.size()) != tinyxml2::XML_SUCCESS)
    throw InputError(source_ + ": bad MJCF fragment: " + std::string(fragment.ErrorStr()));
  const XMLElement* root = fragment.FirstChildElement("fragment");
  for (const XMLElement* c = root->FirstChildElement(); c; c = c->NextSiblingElement())
    body->InsertEndChild(c->DeepClone(scene_.get()));
}

std::string MjcfComposer::Xml() const {
  tinyxml2::XMLPrinter printer;
  scene_->Print(&printer);
  return printer.CStr();
}

}  // namespace swarmsense
