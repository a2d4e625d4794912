#pragma once

namespace uavsim::control {

struct IndiParams {
  // Cut-off of the second-order Butterworth filters on the accelerometer, the gyro and the
  // actuator model's thrust and moment (the same filter on both sides of each increment, so
  // that they are compared at the same delay).
  double filter_cutoff_hz = 20.0;
  // Throws InvalidValue (core/require.h) unless finite and > 0: no upper bound, since a cut-off
  // above 0.45 of the sample rate is taken as that (ButterworthLowPass).
  void validate() const;
};

}  // namespace uavsim::control
