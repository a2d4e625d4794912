#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/clearance/clearance_events.h"
#include "sim/model/world.h"

namespace uavsim::sim {

// Exact clearance and collision monitoring of a spherical vehicle among the static
// geometry of a World (FCL, docs/clearance.md).
//
// Entries, in this order: one per world object (its name and class), one per power
// line (all capsules of all its conductors, class "line"), one per landing pad (a box
// [w, l, LandingPad::kThickness_m] whose top face is centred at position_W, class
// "pad") and, when the world has a ground height, the plane "ground" (class "ground").
//
// Clearance is signed: the gap between the vehicle sphere and an entry, and minus the
// penetration depth while they overlap. Each query computes exactly only what can be
// the nearest entry or touch the vehicle; everything else is ruled out by bounds (an
// entry's last exact value less the distance flown since, its bounding box). Each entry's
// minimum over the queries is settled later, when it is read or every 2048 queries, from
// the positions queried: exactly where it can be lower, by the same bounds elsewhere. So
// the answers are those of an exact query against every entry at every query.
class ClearanceMonitor {
 public:
  // The immutable part: FCL shapes and one BVH (OBBRSS) per distinct mesh of a world.
  // Building it costs the BVHs (about 50 ms per 20k triangles), each built once per
  // distinct mesh and process and kept while the mesh lives (later Geometries of the same
  // meshes reuse them); one Geometry may serve any number of monitors, also from several
  // threads.
  class Geometry {
   public:
    // Throws std::invalid_argument for a shape no query can use (a mesh without
    // triangles, a non-positive size), naming the object.
    explicit Geometry(const World& world);
    ~Geometry();
    Geometry(const Geometry&) = delete;
    Geometry& operator=(const Geometry&) = delete;

    int entryCount() const;
    // Distinct BVHs built (objects sharing a TriangleMesh pointer share one).
    int bvhCount() const;
    // How many Geometries this process has built, for the tests that count what a flight builds.
    static std::int64_t built();

   private:
    friend class ClearanceMonitor;
    struct Impl;
    std::unique_ptr<const Impl> impl_;
  };

  // What one query found.
  struct Sample {
    // Signed clearance to the nearest entry that is not ignored; none when every
    // entry is ignored or there is none.
    std::optional<double> clearance_m;
    int nearest = -1;  // index into clearances(), -1 without a clearance
    // The point of the nearest entry closest to the vehicle centre; the contact point
    // while they overlap.
    Eigen::Vector3d p_nearest_W = Eigen::Vector3d::Zero();
    bool in_contact = false;  // overlapping at least one entry
    int new_collisions = 0;   // collision events that began at this query
  };

  // Work done so far, to show what the bounds save.
  struct Stats {
    std::int64_t queries = 0;
    std::int64_t candidates = 0;     // (entry part, query) pairs considered
    std::int64_t exact = 0;          // narrow-phase distance computations run
    std::int64_t contact_tests = 0;  // FCL collide() calls for penetration depth
  };

  // kExhaustive computes every entry exactly at every query: the reference the bounds
  // are tested against, and the cost they save in the benchmark.
  enum class Mode { kBounded, kExhaustive };

  // Builds its own Geometry. Throws std::invalid_argument for a radius that is not
  // positive and finite (set the vehicle's collision_radius) and as Geometry does.
  ClearanceMonitor(const World& world, double vehicle_radius_m, Mode mode = Mode::kBounded);
  // Uses `geometry`, which must outlive the monitor.
  ClearanceMonitor(const Geometry& geometry, double vehicle_radius_m, Mode mode = Mode::kBounded);
  ~ClearanceMonitor();
  ClearanceMonitor(ClearanceMonitor&&) noexcept;
  ClearanceMonitor& operator=(ClearanceMonitor&&) noexcept;

  // One clearance step: the vehicle sphere centred at p_W at time t_s. Updates the
  // per-entry minima and records a CollisionEvent when an overlap with an entry begins.
  // Throws std::invalid_argument for a non-finite position.
  Sample query(const Eigen::Vector3d& p_W, double t_s);

  // Drops the entry from later queries (minima and events so far are kept): a landing
  // mission ignores the target pad and the ground once the final descent begins.
  // Throws std::invalid_argument for a name that is no entry.
  void setIgnored(const std::string& name);
  bool isIgnored(const std::string& name) const;

  // Per entry, in entry order: the smallest signed clearance so far, when, and where
  // the vehicle centre was. min_m is +infinity until the entry's first query.
  // Settles the minima first (see the class comment), so a monitor is not to be read from
  // several threads at once.
  const std::vector<ObjectClearance>& clearances() const;
  // One event per overlap episode of an entry: time_s and p_W (the contact point) at
  // its first query in overlap, depth_m the deepest penetration seen in the episode.
  const std::vector<CollisionEvent>& collisions() const { return collisions_; }
  const Stats& stats() const;  // settles the minima first
  double vehicleRadius_m() const { return radius_m_; }

 private:
  struct State;
  ClearanceMonitor(std::unique_ptr<const Geometry> owned, double vehicle_radius_m, Mode mode);
  // The entries' minima over the queries since the last settling (the queries keep the
  // ground's themselves): logically const, so that reading them needs no other call.
  void settle() const;
  // One entry's, from its exact values known in the region, [known_begin, known_end) of the
  // settling's list by entry; returns its clearance at the region's last sample.
  double settleEntry(int entry_index, int known_begin, int known_end) const;
  // The exact signed clearance of one entry with the vehicle centred at p_W.
  double entryClearance(int entry_index, const Eigen::Vector3d& p_W) const;

  std::unique_ptr<const Geometry> owned_geometry_;
  const Geometry* geometry_ = nullptr;
  double radius_m_ = 0.0;
  Mode mode_ = Mode::kBounded;
  std::unique_ptr<State> state_;
  mutable std::vector<ObjectClearance> clearances_;
  std::vector<CollisionEvent> collisions_;
  mutable Stats stats_;
};

}  // namespace uavsim::sim
