#include "sim/scenario/mesh_nesting.h"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/scenario/mesh_loader.h"

namespace uavsim::sim {
namespace {

namespace fs = std::filesystem;

// Nesting depth, bounded before assimp sees the file: its importers (rapidjson, the glTF
// and Collada scene builders, aiNode's destructor) recurse once per level.

// The longest chain of nodes through their child links (each node counts, so a lone node
// is 1 deep), or a node on a cycle. Iterative: the graph comes from the file.
struct NodeGraph {
  std::size_t nodes = 0;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> links;  // parent, child

  std::uint32_t add() { return static_cast<std::uint32_t>(nodes++); }
  void link(std::uint32_t parent, std::uint32_t child) { links.emplace_back(parent, child); }

  struct Depth {
    std::size_t deepest = 0;
    std::int64_t on_cycle = -1;
  };

  Depth depth() const {
    // Children as one array, each node's from first[node] to first[node + 1].
    std::vector<std::uint32_t> first(nodes + 1, 0), children(links.size());
    for (const auto& l : links) ++first[l.first + 1];
    for (std::size_t n = 0; n < nodes; ++n) first[n + 1] += first[n];
    std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
    for (const auto& l : links) children[fill[l.first]++] = l.second;

    std::vector<std::uint32_t> depth(nodes, 0);
    std::vector<char> state(nodes, 0);                          // 0 unseen, 1 on the path, 2 done
    std::vector<std::pair<std::uint32_t, std::uint32_t>> path;  // node, its next child
    Depth result;
    for (std::uint32_t start = 0; start < nodes; ++start) {
      if (state[start] != 0) continue;
      state[start] = 1;
      path.emplace_back(start, first[start]);
      while (!path.empty()) {
        auto& [node, next] = path.back();
        if (next < first[node + 1]) {
          const std::uint32_t child = children[next++];
          if (state[child] == 1) {
            result.on_cycle = child;
            return result;
          }
          if (state[child] == 0) {
            state[child] = 1;
            path.emplace_back(child, first[child]);
          }
          continue;
        }
        std::uint32_t below = 0;
        for (std::uint32_t c = first[node]; c < first[node + 1]; ++c) {
          below = std::max(below, depth[children[c]]);
        }
        depth[node] = below + 1;
        result.deepest = std::max<std::size_t>(result.deepest, depth[node]);
        state[node] = 2;
        path.pop_back();
      }
    }
    return result;
  }
};

// `levels` is exact, or 0 when the scan stopped past the limit.
std::string depthProblem(std::size_t levels, const std::string& what) {
  const std::string limit = std::to_string(kMaxMeshNestingDepth);
  return "nests " + what + " " + (levels == 0 ? "more than " + limit : std::to_string(levels)) +
         " levels deep; at most " + limit + " are accepted (real meshes nest a few dozen)";
}

// An attribute value as assimp gets it from pugixml (strconv_escape, parse_wconv_attribute):
// the five named entities and &#N; &#xH; decoded as pugixml does (the code point wrapping
// at 2^32, written as UTF-8 up to 4 bytes), tabs and line breaks as spaces, cut at a NUL
// (assimp copies a C string). Ids and references must match exactly as assimp matches them.
std::string xmlAttributeValue(std::string_view raw) {
  std::string out;
  out.reserve(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const char c = raw[i];
    if (c == '\r' || c == '\n' || c == '\t') {
      out += ' ';
      if (c == '\r' && i + 1 < raw.size() && raw[i + 1] == '\n') ++i;
      continue;
    }
    if (c != '&') {
      out += c;
      continue;
    }
    const std::string_view rest = raw.substr(i + 1);
    static const std::pair<std::string_view, char> kNamed[] = {
        {"amp;", '&'}, {"apos;", '\''}, {"gt;", '>'}, {"lt;", '<'}, {"quot;", '"'}};
    const auto named = std::find_if(std::begin(kNamed), std::end(kNamed),
                                    [&](const auto& e) { return rest.starts_with(e.first); });
    if (named != std::end(kNamed)) {
      out += named->second;
      i += named->first.size();
      continue;
    }
    // &#...; with at least one digit, else left as it is.
    const bool hex = rest.starts_with("#x");
    std::size_t j = rest.starts_with('#') ? (hex ? 2 : 1) : rest.size();
    std::uint32_t code = 0;
    const std::size_t digits_from = j;
    for (; j < rest.size(); ++j) {
      const char d = rest[j];
      const unsigned lower = static_cast<unsigned char>(d | ' ');
      if (d >= '0' && d <= '9') {
        code = (hex ? 16 : 10) * code + static_cast<std::uint32_t>(d - '0');
      } else if (hex && lower >= 'a' && lower <= 'f') {
        code = 16 * code + (lower - 'a' + 10);
      } else {
        break;
      }
    }
    if (j == digits_from || j >= rest.size() || rest[j] != ';') {
      out += c;
      continue;
    }
    const auto byte = [&](std::uint32_t b) {
      out += static_cast<char>(static_cast<std::uint8_t>(b));
    };
    if (code < 0x80) {
      byte(code);
    } else if (code < 0x800) {
      byte(0xC0 | (code >> 6));
      byte(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      byte(0xE0 | (code >> 12));
      byte(0x80 | ((code >> 6) & 0x3F));
      byte(0x80 | (code & 0x3F));
    } else {
      byte(0xF0 | (code >> 18));
      byte(0x80 | ((code >> 12) & 0x3F));
      byte(0x80 | ((code >> 6) & 0x3F));
      byte(0x80 | (code & 0x3F));
    }
    i += j + 1;  // past the ';'
  }
  return out.substr(0, out.find('\0'));
}

// XML as pugixml (assimp's XML parser) reads it: every file, since assimp picks an
// importer by content as well as by name. For a document pugixml accepts the counts are
// exact; where it stops at an error, nothing after the error reaches an importer.
class XmlNestingScan {
 public:
  // Returns the problem, or an empty string.
  std::string run(std::string_view s) {
    s_ = s;
    std::size_t i = 0;
    while ((i = s_.find('<', i)) != std::string_view::npos && ++i < s_.size()) {
      const std::string_view rest = s_.substr(i);
      if (rest[0] == '/') {
        close();
        i = after(">", i);
      } else if (rest[0] == '?') {
        i = after("?>", i + 1);
      } else if (rest.starts_with("!--")) {
        i = after("-->", i + 3);
      } else if (rest.starts_with("![CDATA[")) {
        i = after("]]>", i + 8);
      } else if (rest.starts_with("!DOCTYPE")) {
        i = skipDoctype(i + 1);
      } else if (rest[0] == '!') {
        break;  // pugixml rejects the document here
      } else {
        i = startTag(i);
        if (deepest_ > kMaxMeshNestingDepth) return depthProblem(0, "its XML elements");
      }
    }
    return colladaNodes();
  }

 private:
  // Just past the next `end` at or after `from`, or the end of the text.
  std::size_t after(std::string_view end, std::size_t from) const {
    const std::size_t at = s_.find(end, from);
    return at == std::string_view::npos ? s_.size() : at + end.size();
  }

  static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

  // From just after `<`: the name, the attributes (quoted values skipped whole), then `>`
  // or `/>`. Returns the position after the tag.
  std::size_t startTag(std::size_t i) {
    const std::size_t name_start = i;
    while (i < s_.size() && !isSpace(s_[i]) && s_[i] != '/' && s_[i] != '>') ++i;
    const std::string_view name = s_.substr(name_start, i - name_start);
    const bool is_node = name == "node", is_instance = name == "instance_node";
    // Every value of each: pugixml keeps repeated attributes and assimp takes the first.
    std::string_view attribute;
    std::vector<std::string_view> ids, node_names, urls;
    bool self_closing = false;
    while (i < s_.size() && s_[i] != '>') {
      const char c = s_[i];
      if (c == '"' || c == '\'') {
        const std::size_t end = s_.find(c, i + 1);
        if (end == std::string_view::npos) return s_.size();
        const std::string_view value = s_.substr(i + 1, end - i - 1);
        if (is_node && attribute == "id") ids.push_back(value);
        if (is_node && attribute == "name") node_names.push_back(value);
        if (is_instance && attribute == "url") urls.push_back(value);
        attribute = {};
        i = end + 1;
      } else if (c == '/' && i + 1 < s_.size() && s_[i + 1] == '>') {
        self_closing = true;
        ++i;
      } else if (isSpace(c) || c == '=' || c == '/') {
        ++i;
      } else {
        const std::size_t start = i;
        while (i < s_.size() && !isSpace(s_[i]) && s_[i] != '=' && s_[i] != '>' && s_[i] != '/' &&
               s_[i] != '"' && s_[i] != '\'') {
          ++i;
        }
        attribute = s_.substr(start, i - start);
      }
    }
    if (i >= s_.size()) return i;  // unterminated: pugixml stops here
    open(is_node);
    if (is_node) {
      const std::uint32_t node = open_nodes_.back();
      for (const std::string_view id : ids) ids_[xmlAttributeValue(id)].push_back(node);
      for (const std::string_view n : node_names) names_[xmlAttributeValue(n)].push_back(node);
    }
    if (is_instance && !open_nodes_.empty()) {
      for (const std::string_view url : urls) {
        std::string target = xmlAttributeValue(url);
        if (target.starts_with('#')) target.erase(0, 1);
        instances_.emplace_back(open_nodes_.back(), std::move(target));
      }
    }
    if (self_closing) close();
    return i + 1;
  }

  void open(bool is_node) {
    deepest_ = std::max(deepest_, ++depth_);
    if (is_node) {
      const std::uint32_t node = graph_.add();
      if (!open_nodes_.empty()) graph_.link(open_nodes_.back(), node);
      open_nodes_.push_back(node);
    }
    element_is_node_.push_back(is_node);
  }

  void close() {
    if (depth_ == 0) return;  // a stray end tag: pugixml rejects it
    --depth_;
    if (element_is_node_.back()) open_nodes_.pop_back();
    element_is_node_.pop_back();
  }

  // pugixml's parse_doctype_group: `<!...>` groups nest; `<![ ... ]]>` sections, quoted
  // strings, comments and processing instructions are skipped. From just after `<`.
  std::size_t skipDoctype(std::size_t i) {
    std::size_t depth = 0;
    ++i;  // the '!'
    while (i < s_.size()) {
      const std::string_view rest = s_.substr(i);
      if (rest.starts_with("<![")) {
        std::size_t sections = 0;
        for (i += 3; i < s_.size();) {
          if (s_.substr(i).starts_with("<![")) {
            ++sections;
            i += 3;
          } else if (s_.substr(i).starts_with("]]>")) {
            i += 3;
            if (sections-- == 0) break;
          } else {
            ++i;
          }
        }
      } else if (rest.starts_with("<!--")) {
        i = after("-->", i + 4);
      } else if (rest.starts_with("<!")) {
        ++depth;
        i += 2;
      } else if (rest.starts_with("<?")) {
        i = after("?>", i + 2);
      } else if (rest[0] == '"' || rest[0] == '\'') {
        const std::size_t end = s_.find(rest[0], i + 1);
        i = end == std::string_view::npos ? s_.size() : end + 1;
      } else if (rest[0] == '<') {
        return s_.size();  // pugixml rejects the document here
      } else if (rest[0] == '>') {
        if (depth == 0) return i + 1;
        --depth;
        ++i;
      } else {
        ++i;
      }
    }
    return i;
  }

  // Collada's <node> tree, with each <instance_node url="#x"> as an edge to the nodes
  // assimp may resolve it to (by id, else by name): it builds each instance recursively.
  std::string colladaNodes() {
    for (const auto& [from, target] : instances_) {
      for (const auto* index : {&ids_, &names_}) {
        const auto it = index->find(target);
        if (it == index->end()) continue;
        for (const std::uint32_t to : it->second) graph_.link(from, to);
      }
    }
    const NodeGraph::Depth d = graph_.depth();
    if (d.on_cycle >= 0) {
      return "has a cycle in its node hierarchy: a <node> instances itself through "
             "<instance_node> references; nodes must form a tree";
    }
    if (d.deepest > kMaxMeshNestingDepth) {
      return depthProblem(d.deepest, "its nodes (nested <node> elements and <instance_node>)");
    }
    return {};
  }

  std::string_view s_;
  std::size_t depth_ = 0, deepest_ = 0;
  std::vector<bool> element_is_node_;  // per open element; at most the depth limit long
  std::vector<std::uint32_t> open_nodes_;
  NodeGraph graph_;
  std::unordered_map<std::string, std::vector<std::uint32_t>> ids_, names_;
  std::vector<std::pair<std::uint32_t, std::string>> instances_;
};

// glTF 1 and 2 as rapidjson and assimp's glTF importers read them: the depth of the JSON
// values, and the node graph of `nodes` through each node's `children`: indices into the
// `nodes` array in glTF 2, ids of the `nodes` object in glTF 1.
class GltfNestingScan final : public nlohmann::json_sax<nlohmann::json> {
 public:
  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t n) override {
    if (inChildren() && frames_[1].array) index_links_.emplace_back(frames_[2].index, n);
    return value();
  }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t& s) override {
    if (inChildren() && !frames_[1].array) ids_.link(idOf(frames_[2].key_in_parent), idOf(s));
    return value();
  }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return push(false); }
  bool start_array(std::size_t) override { return push(true); }
  bool key(string_t& k) override {
    frames_.back().key = k;
    return true;
  }
  bool end_object() override { return pop(); }
  bool end_array() override {
    if (frames_.size() == 2 && frames_[0].key == "nodes") {
      index_nodes_ = std::max(index_nodes_, frames_[1].count);
    }
    return pop();
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    error_ = e.what();
    return false;
  }

  // The problem, or an empty string.
  std::string finish(bool parsed) {
    if (too_deep_) return depthProblem(0, "its JSON arrays and objects");
    if (!parsed) {
      return "starts like JSON (glTF) but is not valid JSON: " +
             (error_.empty() ? std::string("it ends early") : error_);
    }
    // Indices past the array are assimp's to refuse; a node count past 2^32 is not in a file.
    NodeGraph indexed;
    indexed.nodes = std::min<std::size_t>(index_nodes_, UINT32_MAX);
    for (const auto& [parent, child] : index_links_) {
      if (parent < indexed.nodes && child < indexed.nodes) {
        indexed.link(static_cast<std::uint32_t>(parent), static_cast<std::uint32_t>(child));
      }
    }
    for (const NodeGraph* graph : {&indexed, &ids_}) {
      const NodeGraph::Depth d = graph->depth();
      if (d.on_cycle >= 0) {
        const std::string node =
            graph == &indexed ? std::to_string(d.on_cycle) : "'" + id_names_[d.on_cycle] + "'";
        return "has a cycle in its node hierarchy: glTF node " + node +
               " is among its own descendants; nodes must form a tree";
      }
      if (d.deepest > kMaxMeshNestingDepth) {
        return depthProblem(d.deepest, "its glTF nodes (through `children`)");
      }
    }
    return {};
  }

 private:
  struct Frame {
    bool array = false;
    std::size_t count = 0;  // elements so far, in an array
    std::string key;        // the current key, in an object
    // Where a node (a frame at depth 2) is in `nodes`.
    std::size_t index = 0;
    std::string key_in_parent;
  };

  bool value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().count;
    return true;
  }

  bool push(bool array) {
    if (frames_.size() >= kMaxMeshNestingDepth) {
      too_deep_ = true;
      return false;
    }
    Frame f;
    f.array = array;
    if (frames_.size() == 2) {
      f.index = frames_[1].count;
      if (!frames_[1].array) f.key_in_parent = frames_[1].key;
    }
    value();
    frames_.push_back(std::move(f));
    return true;
  }

  bool pop() {
    frames_.pop_back();
    return true;
  }

  // In root.nodes[i].children or root.nodes.id.children.
  bool inChildren() const {
    return frames_.size() == 4 && !frames_[0].array && frames_[0].key == "nodes" &&
           !frames_[2].array && frames_[2].key == "children" && frames_[3].array;
  }

  std::uint32_t idOf(const std::string& id) {
    const auto [it, inserted] = id_index_.try_emplace(id, 0);
    if (inserted) {
      it->second = ids_.add();
      id_names_.push_back(id);
    }
    return it->second;
  }

  std::vector<Frame> frames_;
  bool too_deep_ = false;
  std::string error_;
  std::size_t index_nodes_ = 0;
  std::vector<std::pair<std::size_t, std::uint64_t>> index_links_;
  NodeGraph ids_;
  std::unordered_map<std::string, std::uint32_t> id_index_;
  std::vector<std::string> id_names_;
};

std::string gltfNesting(std::string json) {
  // rapidjson leaves UTF-8 unchecked and nlohmann rejects malformed UTF-8: bytes above
  // 0x7f become 0x7f, which changes no structure and keeps ASCII keys and indices.
  for (char& c : json) {
    if (static_cast<unsigned char>(c) > 0x7f) c = '\x7f';
  }
  GltfNestingScan scan;
  const bool parsed =
      nlohmann::json::sax_parse(json.data(), json.data() + json.size(), &scan,
                                nlohmann::json::input_format_t::json, /*strict=*/true);
  return scan.finish(parsed);
}

// Up to `limit` bytes from `offset`, and up to (not including) the first NUL when
// `to_nul`: what assimp's parsers see of a text (pugixml and rapidjson stop there).
std::string readBytes(std::ifstream& in, std::uintmax_t offset, std::uintmax_t limit, bool to_nul) {
  std::string out;
  in.clear();
  in.seekg(static_cast<std::streamoff>(offset));
  std::vector<char> block(std::size_t{1} << 16);  // not on the stack: callers' may be small
  while (out.size() < limit && in) {
    in.read(block.data(), static_cast<std::streamsize>(
                              std::min<std::uintmax_t>(block.size(), limit - out.size())));
    const std::size_t got = static_cast<std::size_t>(in.gcount());
    if (got == 0) break;
    const char* nul =
        to_nul ? static_cast<const char*>(std::memchr(block.data(), '\0', got)) : nullptr;
    out.append(block.data(), nul != nullptr ? static_cast<std::size_t>(nul - block.data()) : got);
    if (nul != nullptr) break;
  }
  return out;
}

std::uint32_t littleEndian32(std::string_view b, std::size_t at) {
  std::uint32_t v = 0;
  for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(b[at + k]);
  return v;
}

// Bounds the nesting of XML (any file), of JSON (a file that starts like it) and of a
// glb's JSON chunk (its magic), whatever the file's name: assimp picks an importer by
// content too.
}  // namespace

void checkMeshNesting(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw MeshLoadError(path, std::string("cannot be opened for reading: ") + std::strerror(errno));
  }
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  const auto fail = [&](const std::string& problem) {
    if (!problem.empty()) throw MeshLoadError(path, problem);
  };
  std::string text = readBytes(in, 0, ec ? UINTMAX_MAX : size, /*to_nul=*/true);
  fail(XmlNestingScan().run(text));

  std::string_view body(text);
  if (body.starts_with("\xEF\xBB\xBF")) body.remove_prefix(3);
  const std::size_t first = body.find_first_not_of(" \t\r\n");
  if (first != std::string_view::npos && (body[first] == '{' || body[first] == '[')) {
    fail(gltfNesting(std::move(text)));
    return;
  }
  // glb, version 1 or 2: a 12-byte header, then the JSON's length, its type, and the JSON.
  const std::string header = readBytes(in, 0, 20, /*to_nul=*/false);
  if (header.size() == 20 && header.starts_with("glTF")) {
    fail(gltfNesting(readBytes(in, 20, littleEndian32(header, 12), /*to_nul=*/true)));
  }
}

}  // namespace uavsim::sim
