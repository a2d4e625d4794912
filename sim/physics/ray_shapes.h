#pragma once

#include <Eigen/Core>

namespace uavsim::sim {

// Exact ray tests in double precision, for a ray o + t d with d a unit vector. Each returns the
// first t >= 0 at which the ray enters the solid, 0 for a ray that starts inside it, +inf when it
// never does. The range casters use them to give the analytic range of the primitive shapes.

// A sphere of radius r centred on c.
double raySphereEntry(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& c,
                      double r);
// A box centred on the origin of its frame with half extents `half` (o and d in that frame).
double rayBoxEntry(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& half);
// A cylinder centred on the origin of its frame, axis z, radius r, half height h (o and d in
// that frame; caps included).
double rayCylinderEntry(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r, double h);
// The capsule from a to b of radius r: a cylinder and two end spheres.
double rayCapsuleEntry(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b, double r);

// The range at which a beam along the ray, up to length L, returns from a thin conductor (the
// capsule a-b of radius r), or +inf. The beam is a cone of full angle divergence_rad: it returns
// when its axis enters the conductor or the conductor crosses its footprint (radius
// divergence * t / 2 at range t), and only where the conductor's diameter is at least
// min_return_fraction of the footprint's (docs/mapping.md, "thin wires"). Through the footprint
// the range is that of the axis's closest approach to the conductor.
double beamWireRange(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double L,
                     const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r,
                     double divergence_rad, double min_return_fraction);
// How far from the conductor's axis a beam that returns can pass: r, plus the footprint radius
// at the farthest range that still returns (r / min_return_fraction) when divergence_rad > 0.
double beamWireReach_m(double r, double divergence_rad, double min_return_fraction);

}  // namespace uavsim::sim
