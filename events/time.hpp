#pragma once
// Time base: integer nanoseconds (as ns-3 does), so sample grids never drift and
// 1.9000000000000001 s and 1.9 s are the same instant.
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
inline double to_seconds(Time t) {
  return static_cast<double>(t) / 1e9;
}  // exact ns / 1e9, rounded once

}  // namespace rescue::events
