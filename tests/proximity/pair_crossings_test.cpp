// A pair's link change within one step, on exact polynomials, against a scan of every
// grid instant (the definition: a link is up at an instant where the distance is below
// the radius; what happens between two instants is no event).
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>

#include "events/pair_crossings.hpp"

namespace rescue::events {
namespace {

core::TaylorModel polynomial(std::initializer_list<double> coefficients) {
  core::TaylorModel f;
  for (double c : coefficients) f.coef[f.terms++] = c;
  return f;  // error 0: the polynomial is the function
}

// The first instant n in [1, n_end] whose link state differs from `up`, by evaluating d
// at every instant; `clear` is how far from the radius every instant before it must be
// for the answer to be unambiguous (else nullopt is returned with ambiguous set).
std::optional<std::int64_t> scanned(const core::TaylorModel& d, double radius, bool up,
                                    std::int64_t n_end, double clear, bool& ambiguous) {
  ambiguous = false;
  for (std::int64_t n = 1; n <= n_end; ++n) {
    const double distance = std::abs(d.value(static_cast<double>(n) * kGridSeconds));
    if (std::abs(distance - radius) <= clear) ambiguous = true;
    if ((distance < radius) != up) return n;
  }
  return std::nullopt;
}

TEST(PairCrossings, AVisitAfterAPassThroughTheWholeBallBetweenTwoInstantsIsFound) {
  // d = p_j - p_i: from 3.3 mm left of the ball, through it at ~3750 m/s between two
  // nanoseconds (near 500 ns, the ball being 2 um wide), to a turning point 0.8 mm right
  // of it (1 us), back, and into it slowly near 2 us: inside from 1987 ns to 2014 ns.
  const core::TaylorModel d =
      polynomial({-0.0033323832118333317, 10000.0, -7499662545.556351, 1666441697037567.0});
  const double radius = 1e-6;
  bool ambiguous = false;
  const auto truth = scanned(d, radius, /*up=*/false, 3000, 1e-12, ambiguous);
  ASSERT_EQ(truth, std::optional<std::int64_t>(1987));  // the fast pass has no instant inside
  ASSERT_FALSE(ambiguous);
  // Before the fix the pass silenced the pair for the rest of the step: nullopt.
  EXPECT_EQ(pair_change(d, d.coef[0], radius, /*up=*/false, 3000), truth);
}

TEST(PairCrossings, RandomCubicsAgreeWithTheScanOfEveryInstant) {
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int compared = 0, entered = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const double radius = std::pow(10.0, -7 + 3 * (unit(rng) + 1) / 2);  // 1e-7 .. 1e-4
    const double scale = radius * std::pow(10.0, 4 * (unit(rng) + 1) / 2);
    const double t = 2e-6;  // a step of 2000 ns
    const core::TaylorModel d =
        polynomial({scale * unit(rng), scale * unit(rng) / t, scale * unit(rng) / (t * t),
                    scale * unit(rng) / (t * t * t)});
    const bool up = std::abs(d.coef[0]) < radius;
    if (std::abs(std::abs(d.coef[0]) - radius) < 1e-3 * radius) continue;
    bool ambiguous = false;
    const auto truth = scanned(d, radius, up, 2000, 1e-9 * scale, ambiguous);
    if (ambiguous) continue;
    ++compared;
    entered += truth.has_value() && !up;
    EXPECT_EQ(pair_change(d, d.coef[0], radius, up, 2000), truth)
        << "trial " << trial << " radius " << radius << " up " << up;
  }
  EXPECT_GT(compared, 3000);
  EXPECT_GT(entered, 100);
}

}  // namespace
}  // namespace rescue::events
