#include "sim/physics/battery.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/require.h"

namespace uavsim::sim {

Battery::Battery(const BatteryParams& p) : params_(p) {
  constexpr const char* kOwner = "battery";
  requireAtLeast(p.cells, 1, kOwner, "cells");
  requirePositive(p.capacity_Ah, kOwner, "capacity_Ah");
  // The discharge curve's three points fall: full > exp > nominal > cutoff > 0.
  requirePositive(p.cutoff_cell_V, kOwner, "cutoff_cell_V");
  requireAbove(p.nominal_cell_V, p.cutoff_cell_V, kOwner, "nominal_cell_V", "cutoff_cell_V");
  requireAbove(p.exp_cell_V, p.nominal_cell_V, kOwner, "exp_cell_V", "nominal_cell_V");
  requireAbove(p.full_cell_V, p.exp_cell_V, kOwner, "full_cell_V", "exp_cell_V");
  // 0 < exp < nominal < 1.
  requireInRange(p.exp_capacity_fraction, 0.0, 1.0, kOwner, "exp_capacity_fraction", Ends::kOpen);
  requireInRange(p.nominal_capacity_fraction, p.exp_capacity_fraction, 1.0, kOwner,
                 "nominal_capacity_fraction", Ends::kOpen);
  requirePositive(p.rated_current_A, kOwner, "rated_current_A");
  requireNonNegative(p.internal_resistance_ohm, kOwner, "internal_resistance_ohm");
  requireInRange(p.motor_efficiency, 0.0, 1.0, kOwner, "motor_efficiency", Ends::kOpenLow);
  requireInRange(p.esc_efficiency, 0.0, 1.0, kOwner, "esc_efficiency", Ends::kOpenLow);
  const double n = p.cells;
  const double Q = p.capacity_Ah;
  const double Q_exp = p.exp_capacity_fraction * Q;
  const double Q_nom = p.nominal_capacity_fraction * Q;
  const double i_r = p.rated_current_A;
  const double E_full = n * p.full_cell_V;
  const double E_nom = n * p.nominal_cell_V;
  A_V_ = E_full - n * p.exp_cell_V;
  B_per_Ah_ = 3.0 / Q_exp;
  K_V_per_Ah_ =
      (E_full - E_nom - A_V_ * (1.0 - std::exp(-B_per_Ah_ * Q_nom))) * (Q - Q_nom) / (Q * Q_nom);
  if (!(K_V_per_Ah_ > 0.0)) {
    throw InvalidValue(kOwner, "polarisation constant K", formatValues(&K_V_per_Ah_, 1) + " V/Ah",
                       "> 0 (the full, exp and nominal points give none)");
  }
  E0_V_ = E_full + p.internal_resistance_ohm * i_r - A_V_;
  last_V_ = min_V_ = openCircuitVoltage_V();
}

double Battery::voltage_V(double current_A) const {
  const double Q = params_.capacity_Ah;
  const double q = drawn_Ah_;
  if (q != charge_Ah_) {
    charge_Ah_ = q;
    polarisation_V_ = K_V_per_Ah_ * Q * q / (Q - q);
    exponential_V_ = A_V_ * std::exp(-B_per_Ah_ * q);
  }
  return E0_V_ - params_.internal_resistance_ohm * current_A - polarisation_V_ + exponential_V_;
}

void Battery::record(double current_A, double dt_s) {
  last_V_ = voltage_V(current_A);
  last_A_ = current_A;
  drawn_Ah_ += current_A * dt_s / 3600.0;
  min_V_ = std::min(min_V_, last_V_);
  if (last_V_ < cutoffVoltage_V() || drawn_Ah_ >= params_.capacity_Ah) cut_off_ = true;
}

bool Battery::drawCurrent(double current_A, double dt_s) {
  if (!cut_off_) record(current_A, dt_s);
  return !cut_off_;
}

bool Battery::drawPower(double power_W, double dt_s) {
  if (cut_off_) return false;
  const double R_eff = params_.internal_resistance_ohm;
  const double V0 = openCircuitVoltage_V();
  const double disc = V0 * V0 - 4.0 * R_eff * power_W;
  if (!(disc >= 0.0)) {
    // The pack cannot deliver this power at any current: it collapses to half its voltage.
    last_V_ = 0.5 * V0;
    min_V_ = std::min(min_V_, last_V_);
    cut_off_ = true;
    return false;
  }
  record(2.0 * power_W / (V0 + std::sqrt(disc)), dt_s);  // the root (V0 - sqrt) / (2 R_eff)
  return !cut_off_;
}

}  // namespace uavsim::sim
