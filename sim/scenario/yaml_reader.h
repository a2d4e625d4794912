#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sim/scenario/input_limits.h"
#include "sim/scenario/key_location.h"
#include "sim/scenario/override.h"

namespace uavsim::sim {

// Where the nodes of one document come from, so that an error can name the file,
// line and column, or the --set that produced the node.
struct YamlSource {
  std::string file;
  std::vector<Override> overrides;
  LoadOptions options;  // of the load, for the files it reads too
};

// A path written in `file`, resolved against that file's folder (absolute paths stay).
std::string resolveRelative(const std::string& file, const std::string& relative);

// Loads a YAML file; throws LoadError for a missing, unreadable or malformed file.
YAML::Node loadYamlFile(const std::string& path, const LoadOptions& options = {});
// The same in two steps: the file's text, then the text parsed (errors name `path`).
std::string readYamlText(const std::string& path, const LoadOptions& options = {});
YAML::Node parseYaml(const std::string& path, const std::string& text);

// The document's one top-level key, `section` (a scenario file's `scenario:`, a world file's
// `world:`); throws LoadError for an empty file, another top-level key or a repeated one.
YAML::Node topSection(const YAML::Node& root, const YamlSource& source, const std::string& section);

// Writes each override into the tree below `root[section]`, creating maps on the way
// (a key that the schema does not know is then reported by the strict reader). Values
// stay plain scalars, so they are converted and validated exactly like file values.
void applyOverrides(YAML::Node root, const std::string& section, const YamlSource& source);

// A closed or open interval a number must lie in, with the words an error uses.
struct Bound {
  double lo = -1e300;
  double hi = 1e300;
  bool lo_open = false;
  bool hi_open = false;
  std::string words = "a finite number";
  // The value's library checks the range (the loader relocates its InvalidValue to the key); the
  // reader checks only that it is a finite number, and records the range for the key reference.
  bool library_checks = false;
  // +infinity (.inf, +.inf) is a value: the library's limit of the range (a filter's cut-off of
  // .inf is no filter). Every other number of a file is finite.
  bool infinity = false;

  static Bound any() { return {}; }
  static Bound positive() { return {0.0, 1e300, true, false, "a positive number"}; }
  static Bound nonNegative() { return {0.0, 1e300, false, false, "a number >= 0"}; }
  static Bound closed(double lo, double hi);
  Bound checkedByLibrary() const {
    Bound b = *this;
    b.library_checks = true;
    return b;
  }
  Bound allowingInfinity() const {
    Bound b = *this;
    b.infinity = true;
    return b;
  }
  bool contains(double value) const;
};

// A node with the dotted path that names it in messages.
struct YamlValue {
  YAML::Node node;
  std::string path;
};

std::string readString(const YamlSource& source, const YamlValue& v);

// A key a MapReader looked at, and what it expected there: tests/sim/scenario/key_tables_test.cc
// holds the key tables (key_tables.h) to these.
struct KeyRead {
  std::string section;  // the key table's path ("scenario.sim", "world.objects[]")
  std::string key;
  // "number", "integer", "seed", "boolean", "string", "name", "vec3", "choice"; "look" for a key
  // only tested or taken as a node (custom shapes).
  std::string kind;
  bool given = false;            // written in the file (or by --set)
  std::vector<double> fallback;  // the default of a number, integer, boolean (0 or 1) or vec3
  std::string fallback_text;     // the default of a string or choice
  std::vector<std::string> choices;
  Bound bound;  // numbers, integers and vec3 elements
};

// Records every key this thread's MapReaders look at into `log` (nullptr: stop).
void recordKeyReads(std::vector<KeyRead>* log);
std::vector<KeyRead>* keyReadLog();

// Strict, located reading of one YAML map: every key must be one of the key table's for the
// map's path (key_tables.h; otherwise the error names the closest allowed key), keys appear
// once, and each value is checked for type, length, finiteness and range as it is read.
class MapReader {
 public:
  // `path` names the map ("scenario.sim", "world.objects.3"); std::logic_error when no key
  // table has it.
  MapReader(const YAML::Node& node, std::string path, const YamlSource& source);

  bool has(std::string_view key) const;
  // The child value; its node is undefined (!IsDefined()) when the key is absent.
  YamlValue value(std::string_view key) const;
  // Where the child value was written (line 0 when the key is absent).
  KeyLocation where(std::string_view key) const;
  // The child value of a required key; LoadError when absent.
  YamlValue required(std::string_view key) const;

  double number(std::string_view key, double fallback, const Bound& bound = Bound::any()) const;
  double requiredNumber(std::string_view key, const Bound& bound = Bound::any()) const;
  std::int64_t integer(std::string_view key, std::int64_t fallback, std::int64_t lo,
                       std::int64_t hi) const;
  // An int whose library checks [lo, hi] (the loader relocates its InvalidValue to the key); the
  // reader records the range for the key reference and checks only that the value is an int.
  int libraryInteger(std::string_view key, int fallback, std::int64_t lo, std::int64_t hi) const;
  std::uint64_t unsignedInteger(std::string_view key, std::uint64_t fallback) const;
  bool boolean(std::string_view key, bool fallback) const;
  std::string string(std::string_view key, const std::string& fallback) const;
  std::string requiredString(std::string_view key) const;
  Eigen::Vector3d vec3(std::string_view key, const Eigen::Vector3d& fallback,
                       const Bound& bound = Bound::any()) const;
  Eigen::Vector3d requiredVec3(std::string_view key, const Bound& bound = Bound::any()) const;

  // One of `options` by name; the error lists them.
  template <class E>
  E choice(std::string_view key, E fallback,
           std::initializer_list<std::pair<std::string_view, E>> options) const {
    return choice(key, fallback, std::span<const std::pair<std::string_view, E>>(options));
  }
  template <class E>
  E choice(std::string_view key, E fallback,
           std::span<const std::pair<std::string_view, E>> options) const {
    if (keyReadLog() != nullptr) {
      KeyRead read = keyRead("choice");
      for (const auto& [option, e] : options) {
        read.choices.emplace_back(option);
        if (e == fallback) read.fallback_text = option;
      }
      note(key, std::move(read));
    }
    if (!has(key)) return fallback;
    const std::string name = readString(source_, value(key));
    std::string list;
    for (const auto& [option, e] : options) {
      if (name == option) return e;
      list += (list.empty() ? "" : ", ") + std::string(option);
    }
    fail(value(key), "expected one of " + list + ", got '" + name + "'");
  }

  // A nested map (absent: an empty map with the same checks).
  MapReader map(std::string_view key) const;
  // The elements of a sequence (absent: none).
  std::vector<YamlValue> sequence(std::string_view key) const;

  const YamlSource& source() const { return source_; }
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }

  [[noreturn]] void fail(const YamlValue& at, const std::string& message) const;

 private:
  // Adds `read` of `key` to this thread's log, when one records.
  void note(std::string_view key, KeyRead read) const;
  static KeyRead keyRead(const char* kind, std::vector<double> fallback = {},
                         const Bound& bound = Bound::any());

  YAML::Node node_;
  // The node as written (null for `key:` with nothing under it), whose position errors
  // about the map name; node_ may be an empty map made in its place.
  YAML::Node written_;
  std::string path_;
  const YamlSource& source_;
  std::string_view section_;  // the key table's path
};

// Where `at` was written (file, line and column, or the --set that wrote it).
KeyLocation locate(const YamlSource& source, const YamlValue& at);

// Located checks on single values, for sequence elements and custom shapes.
[[noreturn]] void failAt(const YamlSource& source, const YamlValue& at, const std::string& message);
double readNumber(const YamlSource& source, const YamlValue& v, const Bound& bound);
std::int64_t readInteger(const YamlSource& source, const YamlValue& v, std::int64_t lo,
                         std::int64_t hi);
std::string readString(const YamlSource& source, const YamlValue& v);
std::vector<double> readNumbers(const YamlSource& source, const YamlValue& v, std::size_t length,
                                const Bound& bound);
// `--set K.i=V` on a key the file leaves out builds a map of indices (applyOverrides).
bool isSetIndexMap(const YamlValue& v);
// The elements of `v`, a sequence of `length`, each with its index; of such a map, only the
// elements it gives, which replace the default's as they would a written sequence's.
std::vector<std::pair<std::size_t, YamlValue>> readElements(const YamlSource& source,
                                                            const YamlValue& v, std::size_t length);
// A sequence of fallback.size() numbers, or the fallback with the elements such a map gives.
std::vector<double> readNumbers(const YamlSource& source, const YamlValue& v,
                                std::vector<double> fallback, const Bound& bound);
Eigen::Vector3d readVec3(const YamlSource& source, const YamlValue& v, const Bound& bound);

}  // namespace uavsim::sim
