#pragma once

namespace uavsim::control {

// Standard gravity (CGPM 1901), the one value every part of uavsim uses.
inline constexpr double kStandardGravity_mps2 = 9.80665;

}  // namespace uavsim::control
