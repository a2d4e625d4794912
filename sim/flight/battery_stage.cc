#include "sim/flight/battery_stage.h"

#include <algorithm>

namespace uavsim::sim {

BatteryStage::BatteryStage(const Scenario& s) : avionics_power_W_(s.vehicle.avionics_power_W) {
  if (s.vehicle.battery) battery_.emplace(*s.vehicle.battery);
}

void BatteryStage::start(FlightData& d) const {
  d.supply_factor = 1.0;
  if (!battery_) return;
  d.battery_V = battery_->lastVoltage_V();
  d.battery_remaining_pct = 100.0 * battery_->remainingFraction();
}

void BatteryStage::limit(const FlightModel& /*model*/, FlightData& d) const {
  if (!battery_) return;
  d.supply_factor = std::min(1.0, battery_->lastVoltage_V() / battery_->nominalVoltage_V());
}

bool BatteryStage::draw(const FlightModel& model, FlightData& d) {
  if (!battery_) return true;
  const bool supplied = battery_->drawPower(
      battery_->electricalPower_W(d.rotor_power_W) + avionics_power_W_, model.dt_s);
  d.battery_V = battery_->lastVoltage_V();
  d.battery_remaining_pct = 100.0 * battery_->remainingFraction();
  return supplied;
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

}  // namespace uavsim::sim
