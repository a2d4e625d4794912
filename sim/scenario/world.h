#pragma once

#include <Eigen/Geometry>

#include "sim/model/world.h"

namespace uavsim::sim {

// What a world is read into is sim/model/world.h; these derive worlds and boxes from it.

// What the planner knows of `world` before the flight: the world without its unknown objects.
World knownPart(const World& world);

// The world box of an object: its shape's box (a mesh's vertices, a voxel file's grid) with its
// eight corners moved by the pose.
Eigen::AlignedBox3d objectBox_W(const WorldObject& object);

// The part of `world` a flight confined to `region` sees (a sortie, docs/osm.md): bounds the
// region's x and y within the world's (z as the world's); the objects, power lines (by their
// conductors' box) and pads whose boxes meet those bounds, the rest left out.
World cropWorld(const World& world, const Eigen::AlignedBox2d& region);

}  // namespace uavsim::sim
