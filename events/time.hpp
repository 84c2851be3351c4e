#pragma once
// Time base: integer nanoseconds (as ns-3 does), so sample grids never drift and
// 1.9000000000000001 s and 1.9 s are the same instant.
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace rescue::events {

using Time = std::int64_t;
inline constexpr Time kSecond = 1'000'000'000;
inline constexpr double kMaxSeconds = 9.0e9;  // |t| bound that fits int64 nanoseconds

// Nearest nanosecond. Precondition: finite, |seconds| <= kMaxSeconds.
inline Time from_seconds(double seconds) {
  return std::llround(seconds * 1e9);
}

// The one rule for a time read from any input (scenario JSON, a samples CSV, the command
// line): finite, |t| <= kMaxSeconds, and on the nanosecond grid, that is t * 1e9 within
// 1e-6 ns (or 4 units in the last place, for large t) of a whole number. A time between
// two grid points has no instant to happen at, and rounding it would move it silently.
// Returns why `seconds` breaks the rule, or nullptr.
inline const char* off_grid(double seconds) {
  if (!std::isfinite(seconds)) return "expected a finite time";
  if (std::abs(seconds) > kMaxSeconds) return "expected a time of at most 9e9 s";
  const double ns = seconds * 1e9, nearest = std::nearbyint(ns);
  const double slack = std::max(1e-6, 4 * (std::nextafter(std::abs(ns), INFINITY) - std::abs(ns)));
  if (std::abs(ns - nearest) > slack)
    return "expected a time on the nanosecond grid (a whole number of nanoseconds)";
  return nullptr;
}
inline double to_seconds(Time t) {
  return static_cast<double>(t) / 1e9;
}  // exact ns / 1e9, rounded once

}  // namespace rescue::events
