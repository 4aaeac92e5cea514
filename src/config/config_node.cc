#include "src/config/config_node.h"

#include <algorithm>
#include <optional>
#include <sstream>

#include "src/core/files.h"
#include "src/core/input_error.h"

namespace swarmsense {

struct ConfigNode::State {
  YAML::Node node;
  std::string file;
  std::string path;  // dotted prefix, "" at the root
  std::vector<std::string> known;
  YAML::Node effective{YAML::NodeType::Map};
  std::vector<std::shared_ptr<State>> children;
};

// Looks a key up without inserting it (non-const operator[] would add a null entry);
// nullopt when absent.
static std::optional<YAML::Node> Get(const YAML::Node& map, const std::string& key) {
  if (!map || !map.IsMap()) return std::nullopt;
  const YAML::Node& const_map = map;
  const YAML::Node value = const_map[key];
  if (!value.IsDefined()) return std::nullopt;
  return value;
}

ConfigNode::ConfigNode(YAML::Node node, std::string file) : state_(std::make_shared<State>()) {
  if (node && !node.IsNull() && !node.IsMap())
    throw InputError(file + ": the top level must be a map of keys");
  state_->node = node;
  state_->file = std::move(file);
}

ConfigNode::ConfigNode(std::shared_ptr<State> state) : state_(std::move(state)) {}

std::string ConfigNode::Where(const std::string& key) const {
  // file and line of the key's value when it is in the file
  std::string where = state_->file;
  const std::optional<YAML::Node> value = Get(state_->node, key);
  if (value && value->Mark().line >= 0)
    where += ":" + std::to_string(value->Mark().line + 1);
  else if (value)
    where += " (command line)";
  return where + ": " + state_->path + key;
}

void ConfigNode::Fail(const std::string& key, const std::string& what) const {
  throw InputError(Where(key) + ": " + what);
}

bool ConfigNode::Has(const std::string& key) const {
  return Get(state_->node, key).has_value();
}

std::optional<std::string> ConfigNode::Lookup(const std::string& key) {
  state_->known.push_back(key);
  const std::optional<YAML::Node> value = Get(state_->node, key);
  if (!value) return std::nullopt;
  if (value->IsNull()) Fail(key, "has no value");
  if (!value->IsScalar()) Fail(key, "must be a single value, not a list or map");
  return value->Scalar();
}

double ConfigNode::Number(const std::string& key, double def, double lo, double hi) {
  double result = def;
  if (const std::optional<std::string> value = Lookup(key)) {
    // parse, then check the range
    const std::string text = *value;
    try {
      size_t used = 0;
      result = std::stod(text, &used);
      if (used != text.size()) throw std::invalid_argument(text);
    } catch (const std::exception&) {
      Fail(key, "must be a number in [" + ExactDouble(lo) + ", " + ExactDouble(hi) + "], got '" +
                    text + "'");
    }
  }
  if (!(result >= lo && result <= hi))
    Fail(key, "must be in [" + ExactDouble(lo) + ", " + ExactDouble(hi) + "], got " +
                  ExactDouble(result));
  state_->effective[key] = ExactDouble(result);
  return result;
}

int64_t ConfigNode::Integer(const std::string& key, int64_t def, int64_t lo, int64_t hi) {
  int64_t result = def;
  if (const std::optional<std::string> value = Lookup(key)) {
    // only plain decimal integers are accepted
    const std::string text = *value;
    try {
      size_t used = 0;
      result = std::stoll(text, &used);
      if (used != text.size()) throw std::invalid_argument(text);
    } catch (const std::exception&) {
      Fail(key, "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                    "], got '" + text + "'");
    }
  }
  if (result < lo || result > hi)
    Fail(key, "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                  "], got " + std::to_string(result));
  state_->effective[key] = std::to_string(result);
  return result;
}

bool ConfigNode::Flag(const std::string& key, bool def) {
  bool result = def;
  if (const std::optional<std::string> value = Lookup(key)) {
    const std::string text = *value;
    if (text == "true")
      result = true;
    else if (text == "false")
      result = false;
    else
      Fail(key, "must be true or false, got '" + text + "'");
  }
  state_->effective[key] = result ? "true" : "false";
  return result;
}

std::string ConfigNode::Choice(const std::string& key, const std::string& def,
                               const std::vector<std::string>& allowed) {
  std::string result = def;
  if (const std::optional<std::string> value = Lookup(key)) result = *value;
  if (std::find(allowed.begin(), allowed.end(), result) == allowed.end()) {
    std::string list;
    for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
    Fail(key, (result.empty() ? std::string("is required") : "unknown value '" + result + "'") +
                  "; allowed: " + list);
  }
  state_->effective[key] = result;
  return result;
}

std::vector<int64_t> ConfigNode::IntegerList(const std::string& key,
                                             const std::vector<int64_t>& def, int64_t lo,
                                             int64_t hi) {
  state_->known.push_back(key);
  std::vector<int64_t> result = def;
  const std::string allowed = "a list of integers in [" + std::to_string(lo) + ", " +
                              std::to_string(hi) + "], e.g. [5, 10, 20]";
  if (const std::optional<YAML::Node> value = Get(state_->node, key)) {
    // every element a plain integer in range
    if (!value->IsSequence() || value->size() == 0) Fail(key, "must be " + allowed);
    result.clear();
    for (const YAML::Node& element : *value) {
      const std::string text = element.IsScalar() ? element.Scalar() : "";
      size_t used = 0;
      int64_t number = 0;
      try {
        number = std::stoll(text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (text.empty() || used != text.size() || number < lo || number > hi)
        Fail(key, "must be " + allowed + ", got '" + text + "'");
      result.push_back(number);
    }
  }
  // recorded as a flow sequence
  YAML::Node list(YAML::NodeType::Sequence);
  list.SetStyle(YAML::EmitterStyle::Flow);
  for (int64_t number : result) list.push_back(std::to_string(number));
  state_->effective[key] = list;
  return result;
}

std::string ConfigNode::Text(const std::string& key, const std::string& def) {
  std::string result = def;
  if (const std::optional<std::string> value = Lookup(key)) result = *value;
  state_->effective[key] = result;
  return result;
}

ConfigNode ConfigNode::Child(const std::string& key) {
  state_->known.push_back(key);
  auto child = std::make_shared<State>();
  child->file = state_->file;
  child->path = state_->path + key + ".";
  if (Has(key)) {
    child->node = *Get(state_->node, key);
    if (!child->node.IsMap() && !child->node.IsNull()) Fail(key, "must be a map of keys");
  }
  state_->effective[key] = child->effective;
  state_->children.push_back(child);
  return ConfigNode(child);
}

void ConfigNode::Finish() const {
  // every key in the file must have been read by somebody
  if (state_->node && state_->node.IsMap()) {
    for (const auto& entry : state_->node) {
      const std::string key = entry.first.Scalar();
      if (std::find(state_->known.begin(), state_->known.end(), key) != state_->known.end())
        continue;
      std::vector<std::string> allowed = state_->known;
      std::sort(allowed.begin(), allowed.end());
      allowed.erase(std::unique(allowed.begin(), allowed.end()), allowed.end());
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      std::string where = state_->file;
      if (entry.first.Mark().line >= 0) where += ":" + std::to_string(entry.first.Mark().line + 1);
      throw InputError(where + ": unknown key '" + state_->path + key + "'; allowed here: " +
                       (list.empty() ? "(none)" : list));
    }
  }
  for (const auto& child : state_->children) ConfigNode(child).Finish();
}

YAML::Node ConfigNode::Effective() const { return state_->effective; }

YAML::Node ParseYaml(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " +
                     e.msg);
  }
}

void SetYamlPath(YAML::Node root, const std::string& dotted_key, const std::string& value) {
  // walk (and create) the maps of every prefix, then set the leaf
  std::vector<std::string> parts;
  std::stringstream stream(dotted_key);
  for (std::string part; std::getline(stream, part, '.');) parts.push_back(part);
  std::vector<YAML::Node> chain{root};
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = chain.back()[parts[i]];
    if (!next.IsMap()) next = YAML::Node(YAML::NodeType::Map);
    chain.back()[parts[i]] = next;
    chain.push_back(chain.back()[parts[i]]);
  }
  chain.back()[parts.back()] = YAML::Node(value);  // a fresh node: no file position
}

std::string EmitYaml(const YAML::Node& node) {
  YAML::Emitter out;
  out << node;
  return std::string(out.c_str()) + "\n";
}

}  // namespace swarmsense
