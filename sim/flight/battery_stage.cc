#include "sim/flight/battery_stage.h"

#include <algorithm>

namespace uavsim::sim {

BatteryStage::BatteryStage(const Scenario& s) : avionics_power_W_(s.vehicle.avionics_power_W) {
  if (s.vehicle.battery) battery_.emplace(*s.vehicle.battery);
}

void BatteryStage::limit(ActuationStage& actuation) const {
  if (!battery_) return;
  const double factor = std::min(1.0, battery_->lastVoltage_V() / battery_->nominalVoltage_V());
  actuation.setMaxRotorSpeed_radps(factor * actuation.motors().ratedMaxSpeed_radps());
}

bool BatteryStage::draw(const MotorModel& motors, double dt_s) {
  if (!battery_) return true;
  return battery_->drawPower(
      battery_->electricalPower_W(motors.mechanicalPower_W()) + avionics_power_W_, dt_s);
}

std::optional<BatterySummary> BatteryStage::summary() const {
  if (!battery_) return std::nullopt;
  BatterySummary b;
  b.consumed_mah = 1000.0 * battery_->chargeDrawn_Ah();
  b.end_voltage_v = battery_->lastVoltage_V();
  b.min_voltage_v = battery_->minVoltage_V();
  b.remaining_pct = 100.0 * battery_->remainingFraction();
  return b;
}

std::optional<double> BatteryStage::voltage_V() const {
  return battery_ ? std::optional<double>(battery_->lastVoltage_V()) : std::nullopt;
}

std::optional<double> BatteryStage::remaining_pct() const {
  return battery_ ? std::optional<double>(100.0 * battery_->remainingFraction()) : std::nullopt;
}

}  // namespace uavsim::sim
