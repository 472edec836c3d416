// Unit conversions used at the tool boundary; everything inside is SI.
#pragma once
#include <numbers>

namespace ew::units {
inline constexpr double kmh_to_ms = 1.0 / 3.6;
inline constexpr double mm = 1e-3;
inline constexpr double two_pi = 2.0 * std::numbers::pi;
inline double hz_to_rad(double f) { return two_pi * f; }
inline double rad_to_hz(double w) { return w / two_pi; }
}  // namespace ew::units
