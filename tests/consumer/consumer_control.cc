// A user's program that needs only the controllers (uavsim-control: Eigen and Clp): the cascade
// holding a hover commands rotor thrusts that sum to the vehicle's weight, and the linear MPC
// (a QP solved by Clp) at rest on its reference, with no disturbance, commands no acceleration.
#include <uavsim/control/cascade_controller.h>
#include <uavsim/control/linear_mpc.h>

#include <cmath>
#include <cstdio>
#include <vector>

int main() {
  using namespace uavsim::control;
  const VehicleConfig vehicle;  // the f450's numbers
  CascadeController cascade(gainsPreset("cascade"), vehicle);
  VehicleState at_rest;
  at_rest.p_W = Eigen::Vector3d(0, 0, 5);
  ReferencePoint hold;
  hold.p_W = at_rest.p_W;
  const ControlOutput out = cascade.update(at_rest, hold, 0.002);
  const double weight_N = vehicle.mass_kg * vehicle.gravity_mps2;
  std::printf("cascade: rotor thrusts sum to %.9f N (weight %.9f N)\n", out.rotor_thrust_N.sum(),
              weight_N);
  if (std::abs(out.rotor_thrust_N.sum() - weight_N) > 1e-9) return 1;

  LinearMpc mpc{MpcParams{}};
  const std::vector<ReferencePoint> preview(mpc.horizon() + 1, hold);
  const MpcSolution s =
      mpc.solve(at_rest.p_W, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), preview);
  std::printf("mpc: %s, largest acceleration %.3g m/s^2\n", s.optimal ? "optimal" : "not optimal",
              s.a_W.cwiseAbs().maxCoeff());
  return s.optimal && s.a_W.cwiseAbs().maxCoeff() < 1e-9 ? 0 : 1;
}
