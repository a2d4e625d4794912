#pragma once

#include "sim/physics/vehicle_params.h"

namespace uavsim::sim {

// A battery pack after Tremblay and Dessaint (2009), "Experimental validation of a battery
// dynamic model for EV applications", without its polarisation-resistance term (the
// filtered current i* taken as 0: at the 5 C of a hover that term, K Q / (Q - q) i, would
// collapse the voltage at 60 % of the charge, which LiPo packs do not do). With q the charge
// drawn (Ah) and i the current (A), the terminal voltage is
//   V = E0 - R i - K Q q / (Q - q) + A exp(-B q) = V0(q) - R i.
// E0, K, A and B come from three points of the discharge curve at the rated current i_r
// (BatteryParams, whole pack = cells x per-cell voltages):
//   A = E_full - E_exp,  B = 3 / Q_exp,
//   K = (E_full - E_nom - A (1 - exp(-B Q_nom))) (Q - Q_nom) / (Q Q_nom),
//   E0 = E_full + R i_r - A.
// A load of electrical power P draws the current that solves P = V i on the upper branch,
//   i = (V0 - sqrt(V0^2 - 4 R P)) / (2 R).
class Battery {
 public:
  // Full. Throws InvalidValue (core/require.h) naming the first parameter out of its range.
  explicit Battery(const BatteryParams& params);

  // The terminal voltage at the present charge for a current i (A).
  double voltage_V(double current_A) const;
  double openCircuitVoltage_V() const { return voltage_V(0.0); }

  // Draws a constant current for dt_s. False once the pack has reached its cut-off.
  bool drawCurrent(double current_A, double dt_s);
  // Draws a constant electrical power for dt_s (the current from P = V i, above). False, and
  // cut off, when the pack cannot deliver P (V0^2 < 4 R_eff P) or its voltage falls below the
  // cut-off.
  bool drawPower(double power_W, double dt_s);

  bool cutOff() const { return cut_off_; }
  double chargeDrawn_Ah() const { return drawn_Ah_; }
  double remainingFraction() const { return 1.0 - drawn_Ah_ / params_.capacity_Ah; }
  double lastVoltage_V() const { return last_V_; }  // under the last load (open circuit before)
  double minVoltage_V() const { return min_V_; }
  double lastCurrent_A() const { return last_A_; }
  double cutoffVoltage_V() const { return params_.cells * params_.cutoff_cell_V; }
  double nominalVoltage_V() const { return params_.cells * params_.nominal_cell_V; }
  // The electrical power the motors draw for a shaft power, through the ESC and the motor.
  double electricalPower_W(double shaft_power_W) const {
    return shaft_power_W / (params_.motor_efficiency * params_.esc_efficiency);
  }
  const BatteryParams& params() const { return params_; }

  // The fitted constants (pack): E0 (V), K (V/Ah), A (V), B (1/Ah).
  double E0_V() const { return E0_V_; }
  double K_V_per_Ah() const { return K_V_per_Ah_; }
  double A_V() const { return A_V_; }
  double B_per_Ah() const { return B_per_Ah_; }

 private:
  void record(double current_A, double dt_s);

  BatteryParams params_;
  double E0_V_ = 0.0;
  double K_V_per_Ah_ = 0.0;
  double A_V_ = 0.0;
  double B_per_Ah_ = 0.0;
  double drawn_Ah_ = 0.0;
  double last_V_ = 0.0;
  double min_V_ = 0.0;
  double last_A_ = 0.0;
  bool cut_off_ = false;
  // The charge terms of voltage_V at drawn_Ah_ == charge_Ah_ (a step asks twice at one charge).
  mutable double charge_Ah_ = -1.0;
  mutable double polarisation_V_ = 0.0;
  mutable double exponential_V_ = 0.0;
};

}  // namespace uavsim::sim
