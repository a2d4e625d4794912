#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/geo/local_frame.h"

namespace uavsim::sim::geo {

// What an import takes from an OpenStreetMap file (docs/osm.md "What is read"), as plain data in
// WGS 84 degrees. Ids are the file's; `ref` names an element as messages do ("way 1016").

// A point feature: a tower or pole (power=tower | pole, or any node of a power line), a tree
// (natural=tree) or an aerialway pylon.
struct OsmNode {
  std::int64_t id = 0;
  LatLon p;
  std::string height;  // the `height` tag, as written; empty when absent
};

// A power line (power=line | minor_line) or an aerialway: its nodes in order.
struct OsmWay {
  std::int64_t id = 0;
  std::map<std::string, std::string> tags;  // only the keys docs/osm.md lists
  std::vector<std::int64_t> node_ids;
  std::vector<LatLon> points;
};

// One polygon of an area: its outer ring and holes, each closed (first point repeated last).
struct OsmPolygon {
  std::vector<LatLon> outer;
  std::vector<std::vector<LatLon>> inners;
};

// A building or forest: a closed way, or a multipolygon relation, as libosmium assembles it.
struct OsmArea {
  char type = 'w';  // 'w' a way, 'r' a relation
  std::int64_t id = 0;
  std::map<std::string, std::string> tags;
  std::vector<OsmPolygon> polygons;
  std::string ref() const { return (type == 'w' ? "way " : "relation ") + std::to_string(id); }
};

struct OsmExtract {
  std::map<std::int64_t, OsmNode> towers;  // by node id
  std::vector<OsmNode> trees;
  std::vector<OsmWay> power_lines;
  std::vector<OsmWay> aerialways;
  std::vector<OsmArea> buildings;
  std::vector<OsmArea> forests;
  // Multipolygon relations whose members the file lacks (an extract's edge): not imported.
  std::vector<std::int64_t> incomplete_relations;
  std::string source;  // the file's name and its replication timestamp, for geo.source
};

// Reads an OpenStreetMap file (.osm.pbf, .osm, .osm.bz2: any format libosmium reads). Throws
// LoadError (FILE: error: ...) for a file that cannot be read (naming the last element read
// when it breaks off), a way whose nodes the file does not hold, an area libosmium cannot
// assemble (a self-intersecting ring, ...), naming the element's id.
OsmExtract readOsm(const std::string& path);

}  // namespace uavsim::sim::geo
