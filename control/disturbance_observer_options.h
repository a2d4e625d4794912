#pragma once

namespace uavsim::control {

struct DisturbanceObserverParams {
  // The force estimate follows the force the model misses as a first-order low-pass of this
  // time constant.
  double force_time_constant_s = 0.02;
  // The same for the moment, faster: the rate loop it feeds is.
  double moment_time_constant_s = 0.05;
  // The air estimate moves so that the drag model explains the horizontal force it misses,
  // with this time constant (slower than the force's, so the two do not fight).
  double wind_time_constant_s = 1.0;

  // Throws InvalidValue (core/require.h) naming the field unless the three are finite and > 0:
  // any time constant is a low-pass (the force's and the moment's are at least the step).
  void validate() const;
};

}  // namespace uavsim::control
