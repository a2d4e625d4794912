#include "sim/geo/osm_reader.h"

// GCC 12 reports libosmium's strlen of an object's user name, inlined into the area assembler, as
// an over-read of an empty region (a false positive of its object-size tracking, the same family
// as GCC bug 105329 that the root CMakeLists.txt silences).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wstringop-overread"
#endif

#include <osmium/area/assembler.hpp>
#include <osmium/area/multipolygon_manager.hpp>
#include <osmium/area/problem_reporter.hpp>
#include <osmium/handler.hpp>
#include <osmium/handler/node_locations_for_ways.hpp>
#include <osmium/index/map/flex_mem.hpp>
#include <osmium/io/any_input.hpp>
#include <osmium/relations/relations_manager.hpp>
#include <osmium/tags/tags_filter.hpp>
#include <osmium/visitor.hpp>

#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>

#include "sim/scenario/load_error.h"

namespace uavsim::sim::geo {
namespace {

const std::set<std::string> kLineTags = {"power", "voltage",  "cables",    "wires",    "name",
                                         "ref",   "operator", "frequency", "circuits", "height"};
const std::set<std::string> kAreaTags = {"building",  "height",     "building:levels",
                                         "landuse",   "natural",    "name",
                                         "leaf_type", "min_height", "roof:height"};
const std::set<std::string> kAerialwayTags = {"aerialway", "name", "height"};

std::map<std::string, std::string> keep(const osmium::TagList& tags,
                                        const std::set<std::string>& keys) {
  std::map<std::string, std::string> out;
  for (const osmium::Tag& t : tags) {
    if (keys.count(t.key()) > 0) out[t.key()] = t.value();
  }
  return out;
}

bool isBuilding(const osmium::TagList& tags) {
  const char* b = tags.get_value_by_key("building");
  return b != nullptr && std::strcmp(b, "no") != 0;
}
bool isForest(const osmium::TagList& tags) {
  return tags.has_tag("landuse", "forest") || tags.has_tag("natural", "wood");
}
bool isPowerLine(const osmium::TagList& tags) {
  return tags.has_tag("power", "line") || tags.has_tag("power", "minor_line");
}
// Aerialways whose rope runs in the air (a magic carpet is a conveyor on the ground).
bool isAerialway(const osmium::TagList& tags) {
  const char* a = tags.get_value_by_key("aerialway");
  return a != nullptr && std::strcmp(a, "magic_carpet") != 0 && std::strcmp(a, "station") != 0 &&
         std::strcmp(a, "pylon") != 0 && std::strcmp(a, "no") != 0;
}

std::string refOf(osmium::item_type type, osmium::object_id_type id) {
  return std::string(osmium::item_type_to_name(type)) + " " + std::to_string(id);
}

// The first problem libosmium's area assembler reports per element: an area it could not
// assemble is refused with it.
class ProblemLog : public osmium::area::ProblemReporter {
 public:
  std::map<std::string, std::string> first;  // element ref -> what

  void note(const std::string& what) { first.emplace(refOf(m_object_type, m_object_id), what); }
  static std::string at(osmium::Location l) {
    std::ostringstream o;
    o.precision(9);
    o << "(lat " << l.lat_without_check() << ", lon " << l.lon_without_check() << ")";
    return o.str();
  }
  void report_duplicate_node(osmium::object_id_type a, osmium::object_id_type b,
                             osmium::Location l) override {
    note("nodes " + std::to_string(a) + " and " + std::to_string(b) + " lie at the same place " +
         at(l));
  }
  void report_touching_ring(osmium::object_id_type node, osmium::Location l) override {
    note("its rings touch at node " + std::to_string(node) + " " + at(l));
  }
  void report_intersection(osmium::object_id_type way1, osmium::Location, osmium::Location,
                           osmium::object_id_type way2, osmium::Location, osmium::Location,
                           osmium::Location l) override {
    note("its outline intersects itself at " + at(l) + " (ways " + std::to_string(way1) + " and " +
         std::to_string(way2) + ")");
  }
  void report_duplicate_segment(const osmium::NodeRef& a, const osmium::NodeRef& b) override {
    note("the segment from node " + std::to_string(a.ref()) + " to node " +
         std::to_string(b.ref()) + " is there twice");
  }
  void report_overlapping_segment(const osmium::NodeRef& a, const osmium::NodeRef& b) override {
    note("segments overlap between nodes " + std::to_string(a.ref()) + " and " +
         std::to_string(b.ref()));
  }
  void report_ring_not_closed(const osmium::NodeRef& n, const osmium::Way*) override {
    note("a ring is not closed at node " + std::to_string(n.ref()) + " " + at(n.location()));
  }
  void report_invalid_location(osmium::object_id_type way, osmium::object_id_type node) override {
    note("way " + std::to_string(way) + " references node " + std::to_string(node) +
         ", which the file does not hold");
  }
};

std::vector<LatLon> ringPoints(const osmium::NodeRefList& ring) {
  std::vector<LatLon> out;
  out.reserve(ring.size());
  for (const osmium::NodeRef& n : ring) out.push_back({n.location().lat(), n.location().lon()});
  return out;
}

class ExtractHandler : public osmium::handler::Handler {
 public:
  ExtractHandler(const std::string& path, OsmExtract& out, ProblemLog& problems)
      : path_(path), out_(out), problems_(problems) {}

  void node(const osmium::Node& n) {
    last_ = refOf(osmium::item_type::node, n.id());
    const osmium::TagList& tags = n.tags();
    const bool tower = tags.has_tag("power", "tower") || tags.has_tag("power", "pole");
    const bool tree = tags.has_tag("natural", "tree");
    if (!tower && !tree) return;
    if (!n.location().valid()) fail(last_ + " has no valid location");
    OsmNode o{n.id(), {n.location().lat(), n.location().lon()}, ""};
    if (const char* h = tags.get_value_by_key("height")) o.height = h;
    if (tower) out_.towers[n.id()] = o;
    if (tree) out_.trees.push_back(o);
  }

  void way(const osmium::Way& w) {
    last_ = refOf(osmium::item_type::way, w.id());
    const osmium::TagList& tags = w.tags();
    const bool line = isPowerLine(tags), aerial = isAerialway(tags);
    const bool area = isBuilding(tags) || isForest(tags);
    if (!line && !aerial && !area) return;
    for (const osmium::NodeRef& n : w.nodes()) {
      if (!n.location().valid()) {
        fail(last_ + " references node " + std::to_string(n.ref()) +
             ", which the file does not hold (or holds without a valid location)");
      }
    }
    if (area && (w.nodes().size() < 4 || !w.is_closed())) {
      fail(last_ + " is tagged as an area (" +
           std::string(isBuilding(tags) ? "building" : "forest") +
           ") but is not a closed ring of at least 3 nodes");
    }
    if (!line && !aerial) return;
    if (w.nodes().size() < 2) fail(last_ + " is a line with fewer than 2 nodes");
    OsmWay o;
    o.id = w.id();
    o.tags = keep(tags, line ? kLineTags : kAerialwayTags);
    for (const osmium::NodeRef& n : w.nodes()) {
      o.node_ids.push_back(n.ref());
      o.points.push_back({n.location().lat(), n.location().lon()});
    }
    (line ? out_.power_lines : out_.aerialways).push_back(std::move(o));
  }

  void area(const osmium::Area& a) {
    OsmArea o;
    o.type = a.from_way() ? 'w' : 'r';
    o.id = a.orig_id();
    const std::string ref = o.ref();
    for (const osmium::OuterRing& outer : a.outer_rings()) {
      OsmPolygon p;
      p.outer = ringPoints(outer);
      for (const osmium::InnerRing& inner : a.inner_rings(outer))
        p.inners.push_back(ringPoints(inner));
      o.polygons.push_back(std::move(p));
    }
    if (o.polygons.empty()) {
      const auto it = problems_.first.find(ref);
      fail(ref + ": libosmium cannot assemble its area: " +
           (it != problems_.first.end() ? it->second : std::string("no closed outer ring")));
    }
    const osmium::TagList& tags = a.tags();
    if (isBuilding(tags)) {
      o.tags = keep(tags, kAreaTags);
      out_.buildings.push_back(std::move(o));
    } else if (isForest(tags)) {
      o.tags = keep(tags, kAreaTags);
      out_.forests.push_back(std::move(o));
    }
  }

  const std::string& last() const { return last_; }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw LoadError(path_, 0, 0, message);
  }

  std::string path_;
  OsmExtract& out_;
  ProblemLog& problems_;
  std::string last_;
};

// The last element a reader got through before the file broke off ("way 12"), or empty.
std::string lastElementRead(const osmium::io::File& file) {
  std::string last;
  try {
    osmium::io::Reader reader{file, osmium::io::read_meta::no};
    while (osmium::memory::Buffer buffer = reader.read()) {
      for (const osmium::OSMObject& o : buffer.select<osmium::OSMObject>()) {
        last = refOf(o.type(), o.id());
      }
    }
  } catch (const std::exception&) {
  }
  return last;
}

}  // namespace

OsmExtract readOsm(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw LoadError(path, 0, 0, "cannot read: not a regular file");
  }
  OsmExtract out;
  ProblemLog problems;
  ExtractHandler handler(path, out, problems);
  try {
    const osmium::io::File file(path);
    osmium::TagsFilter filter{false};
    filter.add_rule(false, osmium::TagMatcher{"building", "no"});
    filter.add_rule(true, osmium::TagMatcher{"building"});
    filter.add_rule(true, osmium::TagMatcher{"landuse", "forest"});
    filter.add_rule(true, osmium::TagMatcher{"natural", "wood"});
    osmium::area::Assembler::config_type config;
    config.problem_reporter = &problems;
    osmium::area::MultipolygonManager<osmium::area::Assembler> areas{config, filter};
    osmium::relations::read_relations(file, areas);

    using Index = osmium::index::map::FlexMem<osmium::unsigned_object_id_type, osmium::Location>;
    Index index;
    osmium::handler::NodeLocationsForWays<Index> locations{index};
    locations.ignore_errors();  // a missing node is reported with its way (ExtractHandler)
    osmium::io::Reader reader{file, osmium::io::read_meta::no};
    const osmium::io::Header header = reader.header();
    std::string stamp = header.get("osmosis_replication_timestamp");
    if (stamp.empty()) stamp = header.get("timestamp");
    out.source = "OpenStreetMap extract " + std::filesystem::path(path).filename().string() +
                 (stamp.empty() ? "" : " (" + stamp + ")");
    osmium::apply(reader, locations, handler,
                  areas.handler([&handler](osmium::memory::Buffer&& buffer) {
                    osmium::apply(buffer, handler);
                  }));
    reader.close();
    areas.for_each_incomplete_relation([&](const osmium::relations::RelationHandle& r) {
      if (isBuilding(r->tags()) || isForest(r->tags())) out.incomplete_relations.push_back(r->id());
    });
  } catch (const LoadError&) {
    throw;
  } catch (const std::exception& e) {
    std::string last = handler.last();
    if (last.empty()) last = lastElementRead(osmium::io::File(path));
    const std::string where = last.empty() ? "before its first element" : "after " + last;
    throw LoadError(path, 0, 0,
                    std::string("cannot be read as OpenStreetMap data (") + e.what() +
                        "); it breaks off " + where);
  }
  return out;
}

}  // namespace uavsim::sim::geo
