#include "src/config/config_node.h"

#include <yaml-cpp/depthguard.h>

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "src/core/did_you_mean.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/core/quoted_value.h"

namespace swarmsense {

struct ConfigNode::State {
  YAML::Node node;
  std::string file;
  std::string path;  // dotted prefix, "" at the root
  std::vector<std::string> known;
  YAML::Node effective{YAML::NodeType::Map};
  std::vector<std::shared_ptr<State>> children;
  // what set a key that is not in the file ("--population 4"), by full dotted path
  std::shared_ptr<const std::map<std::string, std::string>> origins;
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

// ":7" for a node read from line 7 of its file; "" for a node made on the command line.
static std::string LineSuffix(const YAML::Node& node) {
  return node.Mark().line >= 0 ? ":" + std::to_string(node.Mark().line + 1) : "";
}

ConfigNode::ConfigNode(YAML::Node node, std::string file) : state_(std::make_shared<State>()) {
  if (node && !node.IsNull() && !node.IsMap())
    throw InputError(file + LineSuffix(node) + ": the top level must be a map of keys");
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
    where += " (" + SetBy(key) + ")";
  return where + ": " + state_->path + CappedText(key);
}

// What set a key made outside the file: "--population 4", else "command line".
std::string ConfigNode::SetBy(const std::string& key) const {
  if (state_->origins) {
    const auto it = state_->origins->find(state_->path + key);
    if (it != state_->origins->end() && !it->second.empty()) return it->second;
  }
  return "command line";
}

void ConfigNode::SetOrigins(std::map<std::string, std::string> origins) {
  state_->origins = std::make_shared<const std::map<std::string, std::string>>(std::move(origins));
}

std::string ConfigNode::Origin(const std::string& key) const {
  const std::optional<YAML::Node> value = Get(state_->node, key);
  if (!value) return "the default";
  if (value->Mark().line >= 0) return "line " + std::to_string(value->Mark().line + 1);
  return "set by " + SetBy(key);
}

void ConfigNode::Fail(const std::string& key, const std::string& what) const {
  throw InputError(Where(key) + ": " + what);
}

bool ConfigNode::Has(const std::string& key) const { return Get(state_->node, key).has_value(); }

std::vector<std::string> ConfigNode::Keys() const {
  std::vector<std::string> keys;
  if (state_->node && state_->node.IsMap())
    for (const auto& entry : state_->node) keys.push_back(entry.first.Scalar());
  return keys;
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
      Fail(key, "must be a number in [" + ExactDouble(lo) + ", " + ExactDouble(hi) + "], got " +
                    QuotedValue(text));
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
                    "], got " + QuotedValue(text));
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
      Fail(key, "must be true or false, got " + QuotedValue(text));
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
    Fail(key,
         (result.empty() ? std::string("is required")
                         : "unknown value " + QuotedValue(result) + DidYouMean(result, allowed)) +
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
        Fail(key, "must be " + allowed + ", got " + QuotedValue(text));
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

std::string ConfigNode::ValueText(const std::string& key) {
  const std::optional<YAML::Node> value = Get(state_->node, key);
  if (!value || !value->IsSequence()) return Text(key, "");
  // a list of single values, recorded and returned in flow style
  state_->known.push_back(key);
  YAML::Node list(YAML::NodeType::Sequence);
  list.SetStyle(YAML::EmitterStyle::Flow);
  for (const YAML::Node& element : *value) {
    if (!element.IsScalar()) Fail(key, "must be a single value or a list of single values");
    list.push_back(element.Scalar());
  }
  state_->effective[key] = list;
  YAML::Emitter out;
  out << list;
  return out.c_str();
}

std::optional<std::string> ConfigNode::OptionalText(const std::string& key) {
  const std::optional<std::string> value = Lookup(key);
  if (value) state_->effective[key] = *value;
  return value;
}

ConfigNode ConfigNode::Child(const std::string& key) {
  state_->known.push_back(key);
  auto child = std::make_shared<State>();
  child->file = state_->file;
  child->path = state_->path + key + ".";
  child->origins = state_->origins;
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
      std::string where = state_->file;
      if (entry.first.Mark().line >= 0) where += ":" + std::to_string(entry.first.Mark().line + 1);
      // a YAML complex key ("? [a, b]: 1") has no name to report
      if (!entry.first.IsScalar())
        throw InputError(
            where + ": a key" +
            (state_->path.empty() ? "" : " of " + state_->path.substr(0, state_->path.size() - 1)) +
            " is " + (entry.first.IsMap() ? "a map" : "a list") +
            " (a YAML complex key); keys are single words, e.g. 'population'");
      const std::string key = entry.first.Scalar();
      if (std::find(state_->known.begin(), state_->known.end(), key) != state_->known.end())
        continue;
      std::vector<std::string> allowed = state_->known;
      std::sort(allowed.begin(), allowed.end());
      allowed.erase(std::unique(allowed.begin(), allowed.end()), allowed.end());
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(where + ": unknown key " + QuotedValue(state_->path + key) +
                       DidYouMean(key, allowed) +
                       "; allowed here: " + (list.empty() ? "(none)" : list));
    }
  }
  for (const auto& child : state_->children) ConfigNode(child).Finish();
}

YAML::Node ConfigNode::Effective() const { return state_->effective; }

namespace {

// Deepest nesting of lists and maps a swarmsense file may have (configs need three or four).
constexpr int kMaxYamlDepth = 64;
const char* const kTooDeep =
    "lists and maps nested more than 64 levels deep (a swarmsense file "
    "needs a few)";

// ":7" for a position on line 7; "" for none.
std::string MarkSuffix(const YAML::Mark& mark) {
  return mark.line >= 0 ? ":" + std::to_string(mark.line + 1) : "";
}

// "a list", "a map" or "a single value", for messages.
std::string Shape(const YAML::Node& node) {
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  return "a single value";
}

// One walk over a parsed document: a key twice in one map, or nesting deeper than
// kMaxYamlDepth, is an InputError naming the file and line(s).
class StructureCheck {
 public:
  explicit StructureCheck(const std::string& file) : file_(file) {}
  void Visit(const YAML::Node& node, const std::string& path, int depth);

 private:
  void VisitMap(const YAML::Node& map, const std::string& path, int depth);
  const std::string& file_;
  std::set<size_t> visited_;  // start of every list and map seen (an alias repeats one)
};

void StructureCheck::Visit(const YAML::Node& node, const std::string& path, int depth) {
  if (!node.IsMap() && !node.IsSequence()) return;
  // an alias names a list or map seen before (it may even hold itself): walk it once
  if (!visited_.insert(node.Mark().pos).second) return;
  if (depth > kMaxYamlDepth)
    throw InputError(file_ + MarkSuffix(node.Mark()) + ": " + CappedText(path) + ": " + kTooDeep);
  if (node.IsMap()) return VisitMap(node, path, depth);
  size_t index = 0;
  for (const YAML::Node& element : node)
    Visit(element, path + "[" + std::to_string(index++) + "]", depth + 1);
}

void StructureCheck::VisitMap(const YAML::Node& map, const std::string& path, int depth) {
  std::map<std::string, YAML::Mark> seen;  // key -> where it first appeared
  for (const auto& entry : map) {
    // each key once (yaml-cpp keeps both entries, and reads would take the first)
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "";
    const std::string key_path = path.empty() ? key : path + "." + key;
    if (entry.first.IsScalar()) {
      const auto [first, inserted] = seen.emplace(key, entry.first.Mark());
      if (!inserted)
        throw InputError(file_ + MarkSuffix(entry.first.Mark()) + ": duplicate key " +
                         QuotedValue(key_path) + " (first at " + file_ + MarkSuffix(first->second) +
                         "); each key may appear once in a map");
    }
    Visit(entry.first, key_path, depth + 1);
    Visit(entry.second, key_path, depth + 1);
  }
}

// Throws InputError at the first '[' or '{' that opens a flow list or map more than
// kMaxYamlDepth deep, before yaml-cpp's parser recurses into it. A light scan: quoted scalars
// and comments are skipped; in block context a bracket opens a collection only where a node
// starts (after ':', '-', '?', ',' or at the start of a line), as in `a: b[1]` it does not.
void ScanFlowDepth(const std::string& text, const std::string& file) {
  int depth = 0, line = 1;
  char previous = '\n';  // last character that was not a space or tab
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const bool node_start = depth > 0 || previous == '\n' || previous == ':' || previous == '-' ||
                            previous == '?' || previous == ',';
    if (c == '\n') {
      ++line;
    } else if (c == '#' &&
               (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t' || text[i - 1] == '\n')) {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;  // a comment
      continue;
    } else if ((c == '"' || c == '\'') && node_start) {
      // a quoted scalar: to its closing quote ("\" escapes in double quotes, '' in single)
      for (++i; i < text.size() && text[i] != c; ++i) {
        if (text[i] == '\n') ++line;
        if (c == '"' && text[i] == '\\') ++i;
        if (c == '\'' && text[i] == '\'' && i + 1 < text.size() && text[i + 1] == '\'') ++i;
      }
    } else if ((c == '[' || c == '{') && node_start) {
      if (++depth > kMaxYamlDepth)
        throw InputError(file + ":" + std::to_string(line) + ": " + kTooDeep);
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
    if (c != ' ' && c != '\t') previous = c;
  }
}

}  // namespace

YAML::Node ReadYamlFile(const std::string& path, const std::string& what) {
  return ParseYaml(ReadFileOrThrow(path, what, kMaxYamlFileBytes), path);
}

YAML::Node ParseYaml(const std::string& text, const std::string& file) {
  if (text.size() > kMaxYamlFileBytes)
    throw InputError(file + ": " + std::to_string(text.size()) +
                     " bytes of YAML, over the size limit of " +
                     std::to_string(kMaxYamlFileBytes >> 20) + " MiB");
  ScanFlowDepth(text, file);
  // every document of the text (only one is allowed)
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::DeepRecursion& e) {
    throw InputError(file + MarkSuffix(e.mark) + ": " + kTooDeep);
  } catch (const YAML::Exception& e) {
    throw InputError(file + MarkSuffix(e.mark) + ": YAML syntax error: " + CappedText(e.msg));
  }
  if (documents.empty()) return YAML::Node();
  if (documents.size() > 1)
    throw InputError(file + MarkSuffix(documents[1].Mark()) +
                     ": a second YAML document (after "
                     "'---'); a swarmsense file holds one");
  // no key twice, no nesting deeper than a config needs
  StructureCheck(file).Visit(documents[0], "", 1);
  return documents[0];
}

void SetYamlPath(YAML::Node root, const std::string& dotted_key, const std::string& value,
                 const std::string& file) {
  std::vector<std::string> parts;
  std::stringstream stream(dotted_key);
  for (std::string part; std::getline(stream, part, '.');) parts.push_back(part);
  if (parts.empty()) throw std::logic_error("SetYamlPath: empty key");
  // a flag never hides a malformed file: the top level and each map on the way must be maps
  const std::string because = " (the command line sets " + dotted_key + ")";
  if (root.IsDefined() && !root.IsNull() && !root.IsMap())
    throw InputError(file + LineSuffix(root) + ": the top level must be a map of keys, not " +
                     Shape(root) + because);
  std::vector<YAML::Node> chain{root};  // yaml-cpp: assigning a Node would rebind the root
  std::string path;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    path += (i ? "." : "") + parts[i];
    const std::optional<YAML::Node> existing = Get(chain.back(), parts[i]);
    if (existing && !existing->IsNull() && !existing->IsMap())
      throw InputError(file + LineSuffix(*existing) + ": " + path +
                       ": must be a map of keys, not " + Shape(*existing) + because);
    // absent or empty: a new map
    if (!existing || existing->IsNull()) chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
    chain.push_back(chain.back()[parts[i]]);
  }
  // the leaf: a single value (a list or map there is the file's mistake, not replaced), or a
  // flow list "[a, b]" (a campaign's list override), which replaces a list
  const std::optional<YAML::Node> leaf = Get(chain.back(), parts.back());
  const bool list = value.size() >= 2 && value.front() == '[' && value.back() == ']';
  if (leaf && (leaf->IsMap() || (leaf->IsSequence() && !list)))
    throw InputError(file + LineSuffix(*leaf) + ": " + dotted_key +
                     ": must be a single value, not " + Shape(*leaf) + because);
  if (list) {
    // fresh nodes (no file position) of the list's single values
    YAML::Node fresh(YAML::NodeType::Sequence);
    fresh.SetStyle(YAML::EmitterStyle::Flow);
    for (const YAML::Node& element : ParseYaml(value, file + because)) {
      if (!element.IsScalar())
        throw InputError(file + because + ": " + dotted_key + ": a list of single values, got " +
                         value);
      fresh.push_back(element.Scalar());
    }
    chain.back()[parts.back()] = fresh;
    return;
  }
  chain.back()[parts.back()] = YAML::Node(value);  // a fresh node: no file position
}

std::string EmitYaml(const YAML::Node& node) {
  YAML::Emitter out;
  out << node;
  return std::string(out.c_str()) + "\n";
}

}  // namespace swarmsense
