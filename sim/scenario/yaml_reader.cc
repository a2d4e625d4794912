#include "sim/scenario/yaml_reader.h"

#include <utf8proc.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "sim/scenario/input_limits.h"
#include "sim/scenario/key_tables.h"
#include "sim/scenario/load_error.h"

namespace uavsim::sim {
namespace {

std::vector<std::string> splitPath(const std::string& key) {
  // Every component, empty ones included ("a.b." has an empty last one).
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', start)) {
    parts.push_back(key.substr(start, dot - start));
    start = dot + 1;
  }
  parts.push_back(key.substr(start));
  return parts;
}

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string fullOverridePath(const std::string& section, const std::string& key) {
  return key.rfind(section + ".", 0) == 0 ? key : section + "." + key;
}

bool isQuoted(const YAML::Node& node) { return node.Tag() == "!"; }

// A scalar as a message quotes it: at most 80 bytes of it (a value may be megabytes long).
std::string excerpt(const std::string& text) {
  constexpr std::size_t kMaxEcho = 80;
  if (text.size() <= kMaxEcho) return text;
  std::size_t cut = kMaxEcho;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xc0) == 0x80) --cut;  // UTF-8
  return text.substr(0, cut) + "... (" + std::to_string(text.size()) + " bytes)";
}

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined()) return "nothing";
  if (node.IsNull()) return "an empty value";
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a sequence";
  // A quoted scalar is text even when it reads as a bool or a number: say so.
  if (isQuoted(node)) return "the quoted string \"" + excerpt(node.Scalar()) + "\" (unquote it)";
  return "'" + excerpt(node.Scalar()) + "'";
}

// Strict decimal number: no NaN/inf spellings, no trailing text.
std::optional<double> parseDouble(std::string text) {
  if (!text.empty() && text[0] == '+') text.erase(0, 1);
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || text.empty() || !std::isfinite(value)) return std::nullopt;
  return value;
}

template <class Int>
std::optional<Int> parseInt(std::string text) {
  if (!text.empty() && text[0] == '+') text.erase(0, 1);
  Int value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || text.empty()) return std::nullopt;
  return value;
}

// Paths may be long, but not longer than a file system takes (PATH_MAX).
constexpr std::size_t kMaxStringBytes = 4096;

// The offset of the first byte that breaks UTF-8 (or is a control character), or npos.
std::size_t invalidUtf8At(const std::string& s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      if (c < 0x20 || c == 0x7f) return i;
      ++i;
      continue;
    }
    int more = 0;
    std::uint32_t cp = 0;
    if ((c & 0xe0) == 0xc0)
      more = 1, cp = c & 0x1f;
    else if ((c & 0xf0) == 0xe0)
      more = 2, cp = c & 0x0f;
    else if ((c & 0xf8) == 0xf0)
      more = 3, cp = c & 0x07;
    else
      return i;
    if (i + more >= s.size()) return i;
    for (int k = 1; k <= more; ++k) {
      const auto d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xc0) != 0x80) return i;
      cp = (cp << 6) | (d & 0x3f);
    }
    // Overlong forms, surrogates and code points past U+10FFFF are not UTF-8.
    static constexpr std::uint32_t kMin[] = {0, 0x80, 0x800, 0x10000};
    if (cp < kMin[more] || (cp >= 0xd800 && cp <= 0xdfff) || cp > 0x10ffff) return i;
    i += static_cast<std::size_t>(more) + 1;
  }
  return std::string::npos;
}

// The shortest text that reads back as v (360.0000001 is not "360").
std::string formatNumber(double v) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return ec == std::errc() ? std::string(buffer, end) : std::string("?");
}

}  // namespace

Override parseOverride(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw LoadError("--set " + text, 0, 0, "expected KEY=VALUE, e.g. --set sim.seed=3");
  }
  return {text.substr(0, eq), text.substr(eq + 1)};
}

std::string resolveRelative(const std::string& file, const std::string& relative) {
  const std::filesystem::path p(relative);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (std::filesystem::path(file).parent_path() / p).lexically_normal().string();
}

std::string readYamlText(const std::string& path, const LoadOptions& options) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw LoadError(path, 0, 0, "file not found" + (ec ? " (" + ec.message() + ")" : ""));
  }
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw LoadError(path, 0, 0, "not a regular file");
  }
  // yaml-cpp keeps about 180 bytes a byte of text (3.9 GB for a 22 MB list of waypoints).
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (!ec && !options.allow_large && bytes > InputLimits::kMaxYamlFileBytes) {
    throw LoadError(
        path, 0, 0,
        "the file is " + formatBytes(static_cast<double>(bytes)) + "; a YAML file may hold " +
            formatBytes(static_cast<double>(InputLimits::kMaxYamlFileBytes)) +
            " (yaml-cpp needs some 180 times that in memory; --allow-large lifts this)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LoadError(path, 0, 0, "cannot be read");
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw LoadError(path, 0, 0, "cannot be read");
  return text;
}

namespace {

// yaml-cpp 0.7 loops for ever, allocating, on a ',' that begins a line outside a flow
// collection (`[...]`, `{...}`), at the start of a document or in a block (both found by
// tests/fuzz). Before the parser sees the text: such a line is refused, and so is a second
// document ("---" at the start of a line after the first document began).
void refuseWhatHangsTheParser(const std::string& path, const std::string& text) {
  // YAML allows no C0 control character but tab, line feed and carriage return; yaml-cpp loops
  // for ever on some (NULs before a ',', found by tests/fuzz).
  int control_line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++control_line;
      line_start = i + 1;
    } else if (c < 0x20 && c != '\t' && c != '\r') {
      throw LoadError(path, control_line, static_cast<int>(i - line_start) + 1,
                      "invalid YAML: control character " + std::to_string(c) +
                          " (YAML allows only tab, line feed and carriage return)");
    }
  }
  bool began = false;  // whether the first document's content has begun
  int depth = 0;       // open flow collections, outside quotes and comments
  char quote = 0;      // the quote a scalar spanning lines is in
  int line = 1;
  for (std::size_t i = 0; i < text.size(); ++line) {
    std::size_t end = text.find('\n', i);
    if (end == std::string::npos) end = text.size();
    const std::string_view l(text.data() + i, end - i);
    i = end + 1;
    const bool marker = l.substr(0, 3) == "---";
    if (began && marker) {
      throw LoadError(path, line, 1,
                      "a second YAML document; a file holds one (remove the '---' or what "
                      "follows)");
    }
    std::size_t k = line == 1 && l.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;  // byte-order mark
    if (marker) k = 3;
    while (k < l.size() && (l[k] == ' ' || l[k] == '\t' || l[k] == '\r')) ++k;
    if (k >= l.size() || (quote == 0 && (l[k] == '#' || (!began && !marker && l[k] == '%')))) {
      continue;
    }
    if (quote == 0 && depth == 0 && l[k] == ',') {
      throw LoadError(path, line, static_cast<int>(k) + 1,
                      "invalid YAML: a line cannot begin with ',' outside [...] or {...}");
    }
    began = true;
    for (std::size_t c = k; c < l.size(); ++c) {
      const char ch = l[c];
      if (quote != 0) {
        if (ch == quote) quote = 0;
      } else if ((ch == '"' || ch == '\'') &&
                 (c == k || std::string_view(" \t[{,:").find(l[c - 1]) != std::string_view::npos)) {
        quote = ch;  // a quote opens a scalar only where a scalar begins (not "it's")
      } else if (ch == '#' && (c == 0 || l[c - 1] == ' ' || l[c - 1] == '\t')) {
        break;
      } else if (ch == '[' || ch == '{') {
        ++depth;
      } else if ((ch == ']' || ch == '}') && depth > 0) {
        --depth;
      }
    }
  }
}

}  // namespace

YAML::Node parseYaml(const std::string& path, const std::string& text) {
  refuseWhatHangsTheParser(path, text);
  try {
    // A second document would otherwise be dropped without a word.
    std::vector<YAML::Node> documents = YAML::LoadAll(text);
    if (documents.size() > 1) {
      const YAML::Mark mark = documents[1].Mark();
      throw LoadError(
          path, mark.line >= 0 ? mark.line + 1 : 0, mark.line >= 0 ? mark.column + 1 : 0,
          "a second YAML document; a file holds one (remove the '---' or what follows)");
    }
    return documents.empty() ? YAML::Node() : documents.front();
  } catch (const YAML::Exception& e) {
    throw LoadError(path, e.mark.line + 1, e.mark.column + 1, "invalid YAML: " + e.msg);
  }
}

YAML::Node loadYamlFile(const std::string& path, const LoadOptions& options) {
  return parseYaml(path, readYamlText(path, options));
}

void applyOverrides(YAML::Node root, const std::string& section, const YamlSource& source) {
  if (source.overrides.empty() || !root.IsMap() || !root[section].IsMap()) return;
  for (const Override& o : source.overrides) {
    const std::string full = fullOverridePath(section, o.key);
    const std::vector<std::string> parts = splitPath(full);
    const auto usage = [&](const std::string& why) {
      return LoadError("--set " + excerpt(o.key + "=" + o.value), 0, 0, why);
    };
    if (std::any_of(parts.begin(), parts.end(), [](const auto& p) { return p.empty(); })) {
      throw usage("the key has an empty component");
    }
    YAML::Node cur = root[section];
    std::string walked = section;
    for (std::size_t i = 1; i < parts.size(); ++i) {
      const std::string& part = parts[i];
      const bool last = i + 1 == parts.size();
      if (cur.IsSequence()) {
        const auto index = parseInt<std::size_t>(part);
        if (!index || *index >= cur.size()) {
          throw usage("'" + walked + "' has " + std::to_string(cur.size()) + " elements; '" + part +
                      "' is not an index into it");
        }
        if (last) {
          cur[*index] = YAML::Node(o.value);
        } else {
          YAML::Node next = cur[*index];
          cur.reset(next);
        }
      } else if (cur.IsMap()) {
        if (last) {
          cur[part] = YAML::Node(o.value);
        } else {
          if (!cur[part].IsDefined() || cur[part].IsNull()) {
            cur[part] = YAML::Node(YAML::NodeType::Map);
          }
          YAML::Node next = cur[part];
          cur.reset(next);
        }
      } else {
        throw usage("'" + walked + "' is a value, not a section with keys");
      }
      walked += "." + part;
    }
  }
}

YAML::Node topSection(const YAML::Node& root, const YamlSource& source,
                      const std::string& section) {
  if (!root.IsMap() || !root[section].IsDefined()) {
    const YAML::Mark mark = root.Mark();
    // An empty file has no node to point at: its start, then.
    throw LoadError(source.file, mark.line >= 0 ? mark.line + 1 : 1,
                    mark.line >= 0 ? mark.column + 1 : 1,
                    std::string(root.IsDefined() && !root.IsNull() ? "" : "the file is empty; ") +
                        "expected a map with the top-level key '" + section + ":'");
  }
  bool seen = false;
  for (auto it = root.begin(); it != root.end(); ++it) {
    if (it->first.Scalar() != section) {
      failAt(source, {it->first, it->first.Scalar()},
             "unknown top-level key; a " + section + " file holds only '" + section + ":'");
    }
    if (seen) failAt(source, {it->first, section}, "duplicate top-level key '" + section + "'");
    seen = true;
  }
  return root[section];
}

Bound Bound::closed(double lo, double hi) {
  return {lo, hi, false, false, "a number in [" + formatNumber(lo) + ", " + formatNumber(hi) + "]"};
}

bool Bound::contains(double value) const {
  if (lo_open ? !(value > lo) : !(value >= lo)) return false;
  if (hi_open ? !(value < hi) : !(value <= hi)) return false;
  return true;
}

KeyLocation locate(const YamlSource& source, const YamlValue& at) {
  if (!at.node.IsDefined()) return {source.file, 0, 0, at.path, ""};
  const YAML::Mark mark = at.node.Mark();
  if (mark.line >= 0) return {source.file, mark.line + 1, mark.column + 1, at.path, ""};
  // A node without a position was written by --set: name that instead.
  const std::string section = at.path.substr(0, at.path.find('.'));
  for (const Override& o : source.overrides) {
    const std::string full = fullOverridePath(section, o.key);
    if (full == at.path || full.rfind(at.path + ".", 0) == 0 || at.path.rfind(full + ".", 0) == 0) {
      return {o.origin.empty() ? "--set " + excerpt(o.key + "=" + o.value) : o.origin, 0, 0,
              at.path, " (applied to " + source.file + ")"};
    }
  }
  return {source.file, 0, 0, at.path, ""};
}

void failAt(const YamlSource& source, const YamlValue& at, const std::string& message) {
  locate(source, at).fail(message);
}

void KeyLocation::fail(const std::string& message) const {
  throw LoadError(file, line, column, path + ": " + message + suffix);
}

double readNumber(const YamlSource& source, const YamlValue& v, const Bound& bound) {
  std::optional<double> value;
  if (v.node.IsScalar() && !isQuoted(v.node)) {
    const std::string& s = v.node.Scalar();
    value = parseDouble(s);
    if (!value && bound.infinity && (s == ".inf" || s == "+.inf" || s == ".Inf" || s == ".INF")) {
      value = std::numeric_limits<double>::infinity();
    }
  }
  if (!value) {
    failAt(source, v,
           "expected " + bound.words + (bound.infinity ? " or .inf" : "") + ", got " +
               describe(v.node));
  }
  if (!bound.library_checks && !bound.contains(*value)) {
    failAt(source, v, "expected " + bound.words + ", got " + excerpt(v.node.Scalar()));
  }
  return *value;
}

std::int64_t readInteger(const YamlSource& source, const YamlValue& v, std::int64_t lo,
                         std::int64_t hi) {
  std::optional<std::int64_t> value;
  if (v.node.IsScalar() && !isQuoted(v.node)) {
    value = parseInt<std::int64_t>(v.node.Scalar());
    // YAML reads 1e6 or 400.0 as a float; a whole number in any spelling is the integer (as
    // JSON Schema's "integer" takes 1.0). Within +-2^53 every whole double is exact.
    if (!value) {
      const std::optional<double> d = parseDouble(v.node.Scalar());
      if (d && std::trunc(*d) == *d && std::abs(*d) <= 9007199254740992.0) {
        value = static_cast<std::int64_t>(*d);
      }
    }
  }
  const std::string words =
      "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!value || *value < lo || *value > hi) {
    failAt(source, v, "expected " + words + ", got " + describe(v.node));
  }
  return *value;
}

std::string readString(const YamlSource& source, const YamlValue& v) {
  if (!v.node.IsScalar()) failAt(source, v, "expected a string, got " + describe(v.node));
  const std::string& s = v.node.Scalar();
  // Names and paths reach JSON and file names: valid UTF-8, no control characters.
  if (const std::size_t bad = invalidUtf8At(s); bad != std::string::npos) {
    failAt(source, v,
           "expected text in UTF-8 without control characters; byte " + std::to_string(bad) +
               " is not");
  }
  if (s.size() > kMaxStringBytes) {
    failAt(source, v,
           "expected at most " + std::to_string(kMaxStringBytes) + " bytes, got " +
               std::to_string(s.size()));
  }
  return s;
}

namespace {

// --set gives one scalar: a sequence written there whole is set element by element instead.
std::string setElementHint(const YamlValue& v) {
  if (!v.node.IsScalar() || v.node.Mark().line >= 0) return "";
  return "; --set takes one number: set each element (--set " +
         excerpt(v.path.substr(v.path.find('.') + 1)) + ".0=...)";
}

}  // namespace

bool isSetIndexMap(const YamlValue& v) { return v.node.IsMap() && v.node.Mark().line < 0; }

std::vector<std::pair<std::size_t, YamlValue>> readElements(const YamlSource& source,
                                                            const YamlValue& v,
                                                            std::size_t length) {
  std::vector<std::pair<std::size_t, YamlValue>> out;
  if (isSetIndexMap(v)) {
    for (auto it = v.node.begin(); it != v.node.end(); ++it) {
      const std::string part = it->first.Scalar();
      const auto index = parseInt<std::size_t>(part);
      if (!index || *index >= length) {
        failAt(
            source, v,
            "has " + std::to_string(length) + " elements; '" + part + "' is not an index into it");
      }
      out.emplace_back(*index, YamlValue{it->second, v.path + "." + part});
    }
    return out;
  }
  if (!v.node.IsSequence() || v.node.size() != length) {
    std::string got = describe(v.node);
    if (v.node.IsSequence()) got = "a sequence of " + std::to_string(v.node.size());
    failAt(source, v,
           "expected a sequence of " + std::to_string(length) + " numbers, got " + got +
               setElementHint(v));
  }
  for (std::size_t i = 0; i < length; ++i) {
    out.emplace_back(i, YamlValue{v.node[i], v.path + "." + std::to_string(i)});
  }
  return out;
}

std::vector<double> readNumbers(const YamlSource& source, const YamlValue& v,
                                std::vector<double> fallback, const Bound& bound) {
  for (const auto& [i, element] : readElements(source, v, fallback.size())) {
    fallback[i] = readNumber(source, element, bound);
  }
  return fallback;
}

std::vector<double> readNumbers(const YamlSource& source, const YamlValue& v, std::size_t length,
                                const Bound& bound) {
  if (isSetIndexMap(v)) {
    failAt(source, v,
           "is not written in the file and has no default, so --set has no element of it to "
           "replace: write the whole value in the file");
  }
  if (!v.node.IsSequence() || (length > 0 && v.node.size() != length)) {
    const std::string shape = length > 0 ? "a sequence of " + std::to_string(length) + " numbers"
                                         : "a sequence of numbers";
    std::string got = describe(v.node);
    if (v.node.IsSequence()) got = "a sequence of " + std::to_string(v.node.size());
    failAt(source, v, "expected " + shape + ", got " + got + setElementHint(v));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < v.node.size(); ++i) {
    out.push_back(readNumber(source, {v.node[i], v.path + "." + std::to_string(i)}, bound));
  }
  return out;
}

Eigen::Vector3d readVec3(const YamlSource& source, const YamlValue& v, const Bound& bound) {
  const std::vector<double> xs = readNumbers(source, v, 3, bound);
  return {xs[0], xs[1], xs[2]};
}

namespace {
thread_local std::vector<KeyRead>* t_key_reads = nullptr;
}  // namespace

void recordKeyReads(std::vector<KeyRead>* log) { t_key_reads = log; }
std::vector<KeyRead>* keyReadLog() { return t_key_reads; }

MapReader::MapReader(const YAML::Node& node, std::string path, const YamlSource& source)
    // An absent or empty section reads as an empty map. (An absent key is an invalid
    // yaml-cpp node, which cannot be assigned to: choose before constructing.)
    : node_(node.IsDefined() && !node.IsNull() ? node : YAML::Node(YAML::NodeType::Map)),
      written_(node.IsDefined() ? node : YAML::Node()),
      path_(std::move(path)),
      source_(source) {
  const KeySection* section = findKeySection(path_);
  if (section == nullptr) throw std::logic_error("no key table for the section " + path_);
  section_ = section->path;
  if (!node_.IsMap()) fail({node_, path_}, "expected a map of keys, got " + describe(node_));
  std::set<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const YamlValue key{it->first, path_};
    if (!it->first.IsScalar()) fail(key, "a key must be a plain name");
    const std::string name = it->first.Scalar();
    if (!seen.insert(name).second) fail(key, "duplicate key '" + name + "'");
    const auto& keys = section->keys;
    if (std::any_of(keys.begin(), keys.end(), [&](const KeySpec& k) { return k.name == name; })) {
      continue;
    }
    std::string list;
    std::string_view closest;
    std::size_t best = 3;  // suggest only close misspellings
    for (const KeySpec& k : keys) {
      list += (list.empty() ? "" : ", ") + std::string(k.name);
      const std::size_t d = editDistance(name, k.name);
      if (d < best) best = d, closest = k.name;
    }
    std::string message = "unknown key '" + name + "'";
    if (!closest.empty()) message += " (did you mean '" + std::string(closest) + "'?)";
    message += list.empty() ? "; this section takes no keys" : "; expected one of: " + list;
    fail({it->first, path_ + "." + name}, message);
  }
}

KeyRead MapReader::keyRead(const char* kind, std::vector<double> fallback, const Bound& bound) {
  KeyRead read;
  read.kind = kind;
  read.fallback = std::move(fallback);
  read.bound = bound;
  return read;
}

void MapReader::note(std::string_view key, KeyRead read) const {
  if (t_key_reads == nullptr) return;
  read.section = section_;
  read.key = key;
  read.given = node_[std::string(key)].IsDefined();
  t_key_reads->push_back(std::move(read));
}

bool MapReader::has(std::string_view key) const {
  if (t_key_reads != nullptr) note(key, keyRead("look"));
  const YAML::Node child = node_[std::string(key)];
  return child.IsDefined();
}

YamlValue MapReader::value(std::string_view key) const {
  if (t_key_reads != nullptr) note(key, keyRead("look"));
  return {node_[std::string(key)], path_ + "." + std::string(key)};
}

KeyLocation MapReader::where(std::string_view key) const { return locate(source_, value(key)); }

YamlValue MapReader::required(std::string_view key) const {
  if (t_key_reads != nullptr) note(key, keyRead("required"));
  YamlValue v = value(key);
  if (!v.node.IsDefined()) {
    fail({written_.Mark().line >= 0 ? written_ : node_, path_},
         "missing required key '" + std::string(key) + "'");
  }
  return v;
}

void MapReader::fail(const YamlValue& at, const std::string& message) const {
  failAt(source_, at, message);
}

double MapReader::number(std::string_view key, double fallback, const Bound& bound) const {
  if (t_key_reads != nullptr) note(key, keyRead("number", {fallback}, bound));
  return has(key) ? readNumber(source_, value(key), bound) : fallback;
}

double MapReader::requiredNumber(std::string_view key, const Bound& bound) const {
  if (t_key_reads != nullptr) note(key, keyRead("number", {}, bound));
  return readNumber(source_, required(key), bound);
}

std::int64_t MapReader::integer(std::string_view key, std::int64_t fallback, std::int64_t lo,
                                std::int64_t hi) const {
  if (t_key_reads != nullptr) {
    note(key, keyRead("integer", {static_cast<double>(fallback)},
                      {static_cast<double>(lo), static_cast<double>(hi), false, false, ""}));
  }
  return has(key) ? readInteger(source_, value(key), lo, hi) : fallback;
}

int MapReader::libraryInteger(std::string_view key, int fallback, std::int64_t lo,
                              std::int64_t hi) const {
  if (t_key_reads != nullptr) {
    Bound bound{static_cast<double>(lo), static_cast<double>(hi), false, false, ""};
    note(key, keyRead("integer", {static_cast<double>(fallback)}, bound.checkedByLibrary()));
  }
  if (!has(key)) return fallback;
  const YamlValue v = value(key);
  std::optional<int> parsed;
  if (v.node.IsScalar() && !isQuoted(v.node)) parsed = parseInt<int>(v.node.Scalar());
  if (!parsed) {
    fail(v, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                "], got " + describe(v.node));
  }
  return *parsed;
}

std::uint64_t MapReader::unsignedInteger(std::string_view key, std::uint64_t fallback) const {
  if (t_key_reads != nullptr) {
    note(key, keyRead("seed", {static_cast<double>(fallback)}));
  }
  if (!has(key)) return fallback;
  const YamlValue v = value(key);
  std::optional<std::uint64_t> parsed;
  if (v.node.IsScalar() && !isQuoted(v.node)) parsed = parseInt<std::uint64_t>(v.node.Scalar());
  if (!parsed) fail(v, "expected an integer in [0, 2^64 - 1], got " + describe(v.node));
  return *parsed;
}

bool MapReader::boolean(std::string_view key, bool fallback) const {
  if (t_key_reads != nullptr) note(key, keyRead("boolean", {fallback ? 1.0 : 0.0}));
  if (!has(key)) return fallback;
  const YamlValue v = value(key);
  if (v.node.IsScalar() && !isQuoted(v.node)) {
    const std::string s = v.node.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  fail(v, "expected true or false, got " + describe(v.node));
}

std::string MapReader::string(std::string_view key, const std::string& fallback) const {
  if (t_key_reads != nullptr) {
    KeyRead read = keyRead("string");
    read.fallback_text = fallback;
    note(key, std::move(read));
  }
  return has(key) ? readString(source_, value(key)) : fallback;
}

std::string MapReader::requiredString(std::string_view key) const {
  if (t_key_reads != nullptr) note(key, keyRead("name"));
  const YamlValue v = required(key);
  std::string s = readString(source_, v);
  if (s.empty()) fail(v, "expected a non-empty string");
  // Required strings are names: each must read on a screen as what it is, and two spellings
  // of one name (NFC, NFD) are one name. So no C1 control, format character (bidi overrides
  // and isolates reorder a report's text, zero-width ones hide) or line or paragraph separator,
  // not blank, and kept in NFC.
  bool blank = true;
  for (utf8proc_ssize_t at = 0; at < static_cast<utf8proc_ssize_t>(s.size());) {
    utf8proc_int32_t cp = 0;
    const utf8proc_ssize_t n =
        utf8proc_iterate(reinterpret_cast<const utf8proc_uint8_t*>(s.data()) + at,
                         static_cast<utf8proc_ssize_t>(s.size()) - at, &cp);
    if (n <= 0) fail(v, "expected text in UTF-8");  // readString already refused it
    const utf8proc_category_t category = utf8proc_category(cp);
    if (category == UTF8PROC_CATEGORY_CC || category == UTF8PROC_CATEGORY_CF ||
        category == UTF8PROC_CATEGORY_ZL || category == UTF8PROC_CATEGORY_ZP) {
      char code[16];
      std::snprintf(code, sizeof code, "U+%04X", static_cast<unsigned>(cp));
      fail(v, "a name cannot hold " + std::string(code) + " (a " +
                  (category == UTF8PROC_CATEGORY_CC   ? "control character"
                   : category == UTF8PROC_CATEGORY_CF ? "format character, e.g. a bidi override"
                                                      : "line or paragraph separator") +
                  ", at byte " + std::to_string(at) + ")");
    }
    if (category != UTF8PROC_CATEGORY_ZS) blank = false;
    at += n;
  }
  if (blank) fail(v, "expected a name, got only spaces");
  if (utf8proc_uint8_t* nfc = utf8proc_NFC(reinterpret_cast<const utf8proc_uint8_t*>(s.c_str()))) {
    s = reinterpret_cast<const char*>(nfc);
    std::free(nfc);
  }
  // Required strings are names: they name folders and fill report tables.
  if (s.size() > InputLimits::kMaxNameBytes) {
    fail(v, "expected a name of at most " + std::to_string(InputLimits::kMaxNameBytes) +
                " bytes, got " + std::to_string(s.size()));
  }
  return s;
}

Eigen::Vector3d MapReader::vec3(std::string_view key, const Eigen::Vector3d& fallback,
                                const Bound& bound) const {
  if (t_key_reads != nullptr) {
    note(key, keyRead("vec3", {fallback.x(), fallback.y(), fallback.z()}, bound));
  }
  if (!has(key)) return fallback;
  const std::vector<double> xs =
      readNumbers(source_, value(key), {fallback.x(), fallback.y(), fallback.z()}, bound);
  return {xs[0], xs[1], xs[2]};
}

Eigen::Vector3d MapReader::requiredVec3(std::string_view key, const Bound& bound) const {
  if (t_key_reads != nullptr) note(key, keyRead("vec3", {}, bound));
  return readVec3(source_, required(key), bound);
}

MapReader MapReader::map(std::string_view key) const {
  const YamlValue v = value(key);
  MapReader child(v.node, v.path, source_);
  // An absent section is located where its parent was written.
  if (!v.node.IsDefined()) child.written_.reset(written_.Mark().line >= 0 ? written_ : node_);
  return child;
}

std::vector<YamlValue> MapReader::sequence(std::string_view key) const {
  const YamlValue v = value(key);
  std::vector<YamlValue> out;
  if (!v.node.IsDefined() || v.node.IsNull()) return out;
  if (!v.node.IsSequence()) fail(v, "expected a sequence, got " + describe(v.node));
  for (std::size_t i = 0; i < v.node.size(); ++i) {
    out.push_back({v.node[i], v.path + "." + std::to_string(i)});
  }
  return out;
}

}  // namespace uavsim::sim
