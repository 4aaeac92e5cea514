// Strict, typed reading of YAML configs.
//
// A ConfigNode wraps one YAML map. Each typed read names its key, default and allowed
// values; the value (or the default) is recorded in an "effective" tree, so the config with
// every default filled in can be written next to the results without listing keys twice.
// Finish() rejects keys nobody read. Every error is an InputError naming the file, line,
// full key path and what is allowed, e.g.
//   configs/foraging/dynamic.yaml:7: evolution.population: must be an integer in [6, 100000],
//   got 'many'
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace swarmsense {

class ConfigNode {
 public:
  // The root map of a parsed document; `file` is used in messages.
  ConfigNode(YAML::Node node, std::string file);

  // A number in [lo, hi]; `def` when the key is absent.
  double Number(const std::string& key, double def, double lo, double hi);
  // An integer in [lo, hi]; `def` when the key is absent.
  int64_t Integer(const std::string& key, int64_t def, int64_t lo, int64_t hi);
  // true / false.
  bool Flag(const std::string& key, bool def);
  // One of `allowed`.
  std::string Choice(const std::string& key, const std::string& def,
                     const std::vector<std::string>& allowed);
  // A list of integers, each in [lo, hi], at least one; `def` when the key is absent.
  std::vector<int64_t> IntegerList(const std::string& key, const std::vector<int64_t>& def,
                                   int64_t lo, int64_t hi);
  // Any text (file paths, names).
  std::string Text(const std::string& key, const std::string& def);
  // A single value as text, or a list of single values as a flow list "[3, 3]" (an override's
  // value, read back by SetYamlPath); "" when absent.
  std::string ValueText(const std::string& key);
  // Any text, in the effective tree only when given: a key added later leaves the records of
  // files without it unchanged.
  std::optional<std::string> OptionalText(const std::string& key);
  // The nested map under `key` (an empty map when absent).
  ConfigNode Child(const std::string& key);
  // True when `key` is present in the file.
  bool Has(const std::string& key) const;
  // The keys present in this map, in file order (for maps of names, e.g. robot profiles).
  std::vector<std::string> Keys() const;

  // Throws InputError for the first key in this map or a child map that nobody read.
  void Finish() const;
  // The effective tree: every key read, with defaults filled in.
  YAML::Node Effective() const;
  // Throws InputError "Where(key): what" (for checks across keys).
  [[noreturn]] void Fail(const std::string& key, const std::string& what) const;
  // Where this map is, for messages: "file:line: path", or for a key set outside the file
  // "file (--population 4): path".
  std::string Where(const std::string& key) const;
  // Where a key's value came from, for messages about other keys: "line 7", "set by
  // --population 4", or "the default".
  std::string Origin(const std::string& key) const;
  // On the root: what set each key that is not in the file (full dotted path -> "--flag
  // value"), shared with every child map.
  void SetOrigins(std::map<std::string, std::string> origins);

 private:
  struct State;
  explicit ConfigNode(std::shared_ptr<State> state);
  std::optional<std::string> Lookup(const std::string& key);  // marks key as known
  std::string SetBy(const std::string& key) const;
  std::shared_ptr<State> state_;
};

// Parses YAML text of one document. InputError with file and line for a syntax error, a key
// given twice in one map (both lines named), lists and maps nested more than 64 deep, a second
// document, or text longer than kMaxYamlFileBytes (src/core/files.h).
YAML::Node ParseYaml(const std::string& text, const std::string& file);

// Reads and parses a YAML file of at most kMaxYamlFileBytes (a regular file: see
// ReadFileOrThrow); `what` names it in messages ("config file").
YAML::Node ReadYamlFile(const std::string& path, const std::string& what);

// Sets "a.b.c" = value in `root` (a command-line override), creating maps on the way. Throws
// InputError naming `file` and the line when the top level or a map on the way is a list or a
// single value, or the leaf is a list or map: a flag never hides a malformed file. A value
// "[a, b, ...]" is a list (a campaign's list override, ConfigNode::ValueText), which may
// replace the file's list.
void SetYamlPath(YAML::Node root, const std::string& dotted_key, const std::string& value,
                 const std::string& file);

// Emits a YAML tree as text (block style).
std::string EmitYaml(const YAML::Node& node);

}  // namespace swarmsense
