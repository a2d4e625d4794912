#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/physics/bullet_mesh.h"
#include "sim/physics/rigid_state.h"
#include "sim/physics/vehicle_params.h"

namespace uavsim::sim {

// A static collision object registered with the world; `name` appears in contact reports.
struct StaticObjectInfo {
  std::string name;          // unique in the world; "ground" is the ground
  std::string object_class;  // free text for reports (tower, tree, ..., "ground")
  bool solid = true;         // see PhysicsWorld::setSolid
};

// The vehicle touching one static object after a step: the deepest point of the contact.
struct Contact {
  int object_id = -1;                             // index for PhysicsWorld::staticObject()
  std::string_view object;                        // its name; valid as long as the world lives
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // point on the object's surface
  Eigen::Vector3d n_W = Eigen::Vector3d::Zero();  // unit normal from the object towards the body
  // Penetration of the vehicle sphere into the object, m: positive when overlapping, down to
  // -PhysicsWorld::kContactTolerance_m for a touch. Bullet's contacts are speculative (the
  // solver stops an approaching body at the surface), so a landed or resting body sits at depth
  // ~0; only an impact faster than 2 cm per step overlaps (by at most one step's travel).
  double depth_m = 0.0;
};

// The quadcopter as one Bullet rigid body (double precision) among static obstacles.
//
// The body has the vehicle's mass and diagonal principal inertia, no damping, restitution 0, and
// is never deactivated. Its collision shape is a sphere of collision_radius_m about the centre of
// mass, enclosing frame and propellers, so a contact means a propeller tip could touch. Gravity
// is -kStandardGravity_mps2 along z_W. Bullet integrates semi-implicit Euler with a fixed step,
// forces and torques evaluated at the start of the step:
//   v <- v + (F / m) dt,  omega_W <- omega_W + I_W^-1 tau dt + gyroscopic term,
//   p <- p + v dt,        q <- Rot(omega_W dt) q   (with the new velocities; Rot is the
//                                                exact rotation by |omega| dt about omega).
// The gyroscopic term omega x I omega is integrated implicitly in body axes
// (BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY, one Newton step): stable for fast spins; on a
// torque-free precession of rate lambda it turns by atan(lambda dt) and keeps a factor
// 1 / sqrt(1 + (lambda dt)^2) of the transverse rate per step. Contacts are Bullet's: speculative
// within 2 cm (an approaching body is stopped at the surface), deeper overlaps pushed out by
// split impulse (position only, so a crash does not bounce), continuous collision detection when
// a step moves the body more than its radius.
//
// Bullet types stay inside physics_world.cc: the library links Bullet privately and only its own
// sources are compiled with BT_USE_DOUBLE_PRECISION, so no Bullet header may leak out of here.
class PhysicsWorld {
 public:
  // Contacts closer than this (m of separation) count as touching.
  static constexpr double kContactTolerance_m = 1e-3;

  // ground_height_m, when set, adds the ground z_W <= height named "ground" (object id 0): a
  // slab 200 km wide and 100 m thick, which the broad phase can skip at altitude, unlike a plane.
  // Throws std::invalid_argument for non-positive or non-finite mass, inertia, kf, collision
  // radius or dt_s, negative km or drag, a non-finite initial state, or a q_WB whose norm is
  // not 1 within 1e-6 (it is normalised).
  PhysicsWorld(const VehicleParams& params, std::optional<double> ground_height_m,
               const RigidState& initial, double dt_s);
  ~PhysicsWorld();
  PhysicsWorld(PhysicsWorld&&) noexcept;
  PhysicsWorld& operator=(PhysicsWorld&&) noexcept;
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Static obstacles, in the pose X_WO of the object frame O. Each returns the object id.
  // All throw std::invalid_argument for a name already used or for non-positive dimensions.
  // A box of full edge lengths size_m centred on O.
  int addStaticBox(const std::string& name, const std::string& object_class,
                   const Eigen::Vector3d& size_m, const Eigen::Isometry3d& X_WO);
  int addStaticSphere(const std::string& name, const std::string& object_class, double radius_m,
                      const Eigen::Vector3d& p_WO);
  // Axis z_O, centred on O, height_m end to end.
  int addStaticCylinder(const std::string& name, const std::string& object_class, double radius_m,
                        double height_m, const Eigen::Isometry3d& X_WO);
  // Axis z_O, centred on O; length_m between the centres of the two end caps (0 is a sphere).
  int addStaticCapsule(const std::string& name, const std::string& object_class, double radius_m,
                       double length_m, const Eigen::Isometry3d& X_WO);
  // Triangles index vertices_O (metres, frame O). The data is copied. Also throws for an empty
  // mesh or an index out of range.
  int addStaticTriangleMesh(const std::string& name, const std::string& object_class,
                            const std::vector<Eigen::Vector3d>& vertices_O,
                            const std::vector<Eigen::Vector3i>& triangles,
                            const Eigen::Isometry3d& X_WO);
  // The same with a mesh already built for Bullet, which the world shares (worlds of the same
  // meshes, one per flight of a batch, build each mesh's BVH once).
  int addStaticTriangleMesh(const std::string& name, const std::string& object_class,
                            std::shared_ptr<const BulletMesh> mesh, const Eigen::Isometry3d& X_WO);

  // Capsules of one radius from a_W[k] to b_W[k] (world frame), together one object: the
  // conductors of a power line. Throws as above, and for no segment or unequal counts.
  int addStaticCapsuleChain(const std::string& name, const std::string& object_class,
                            double radius_m, const std::vector<Eigen::Vector3d>& a_W,
                            const std::vector<Eigen::Vector3d>& b_W);

  // Objects are solid by default: the solver keeps the vehicle out of them. A non-solid
  // object is still detected and reported in contacts(), but the vehicle passes into it,
  // so the penetration it reports is the overlap the flight actually reached (a run ends
  // at its first collision with an obstacle; only the ground and pads need to carry it).
  void setSolid(int id, bool solid);

  // Moves object `id` to X_WO (a kinematic body: a bird, a ground vehicle). Bullet sees it
  // there from the next step on; the vehicle's contact with it is reported, not resolved,
  // unless the object is solid. Throws std::invalid_argument for a non-rigid transform.
  void setPose(int id, const Eigen::Isometry3d& X_WO);

  // Multiplies each rotor's thrust kf w^2 (the ground effect); all 1 until set. Throws
  // std::invalid_argument for a factor that is not finite and positive.
  void setRotorThrustFactors(const Eigen::Vector4d& factors);

  // In free flight (no contact with a solid object) Bullet's islands and solver only add the
  // external impulses to the velocities; the world then does that directly, with the
  // solver's own expressions, which gives the same numbers for a third of the cost. And while
  // no object's box is within the vehicle's radius and half a metre, collision detection, which
  // would find nothing, is skipped. Off runs Bullet's full pipeline every step (for comparison
  // in tests).
  void setFreeFlightShortcut(bool enabled);
  // Steps so far whose collision detection was skipped, far from everything.
  std::int64_t collisionDetectionSkips() const;

  int numStaticObjects() const;
  const StaticObjectInfo& staticObject(int id) const;  // asserts 0 <= id < numStaticObjects()

  // One physics step of dt_s. Rotor k (speed magnitude w_k >= 0) pushes kf w_k^2 along z_B at its
  // position in the X layout, which gives the roll and pitch moments, and twists the body by
  // -spin_k km w_k^2 about z_B (spin_k = +1 for rotors 0 and 2, -1 for 1 and 3). Body drag is
  // F_B = -drag .* |v_air| v_air_B with v_air_B = R_BW (v_W - wind_W), applied at the centre of
  // mass. Then exactly one Bullet step of dt_s. No allocation in the steady state.
  // With vehicle aero model kFull (docs/vehicle.md) each rotor also adds rotorAeroWrench at its
  // hub from the hub's own air velocity (v_air_B + omega_B x r_k), and the rotors' inertia adds
  // rotorInertiaTorque_B from their speeds and their accelerations rotor_accel_radps2 over the
  // step; kBodyDragOnly computes exactly the forces above and nothing else.
  void step(const Eigen::Vector4d& rotor_speed_radps, const Eigen::Vector4d& rotor_accel_radps2,
            const Eigen::Vector3d& wind_W);
  // The same with the rotor accelerations 0.
  void step(const Eigen::Vector4d& rotor_speed_radps, const Eigen::Vector3d& wind_W);

  RigidState state() const;
  // Teleports the body (contacts are refreshed at the next step). Throws like the constructor.
  void setState(const RigidState& state);

  // The vehicle's contacts after the last step, one per touching object (its deepest point), in
  // the order Bullet reports them. They come from the step's collision detection (at the pose
  // before the step, as the solver saw them) re-evaluated at the pose after it, so a contact
  // that forms during a step shows after the next one. Empty before the first step.
  const std::vector<Contact>& contacts() const;

  double dt_s() const;
  double time_s() const;  // steps taken times dt_s

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace uavsim::sim
