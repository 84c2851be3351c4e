#include "events/pair_crossings.hpp"

#include <algorithm>

namespace rescue::events {

namespace {

// f reaching zero once its polynomial is past zero by more than its error.
core::TaylorModel proved_part(core::TaylorModel f) {
  f.coef[0] -= f.error;
  return f;
}

}  // namespace

std::optional<std::int64_t> pair_change(const core::TaylorModel& d, double d0, double radius,
                                        bool up, std::int64_t n_end, bool proved) {
  auto side_minus_radius = [&](const core::TaylorModel& x, double sign) {  // sign x - radius
    core::TaylorModel f = x;
    for (int k = 0; k < f.terms; ++k) f.coef[k] *= sign;
    f.coef[0] -= radius;
    return proved && up ? proved_part(f) : f;
  };
  if (up) {
    const auto above = core::first_reach(side_minus_radius(d, 1.0), n_end, kGridSeconds, false);
    const auto below = core::first_reach(side_minus_radius(d, -1.0), n_end, kGridSeconds, false);
    if (above && below) return std::min(*above, *below);
    return above ? above : below;
  }
  // Down: the first grid instant inside the ball, entered from the side the pair is on.
  // A pass through the whole ball between two instants puts the pair on the other side:
  // the search goes on from that instant, from that side.
  core::TaylorModel from = d;  // d over the instants after `begin`
  double side = d0 >= 0 ? 1.0 : -1.0;
  for (std::int64_t begin = 0; begin < n_end;) {
    core::TaylorModel f = side_minus_radius(from, side);  // radius - side d, > 0 inside
    for (int k = 0; k < f.terms; ++k) f.coef[k] = -f.coef[k];
    if (proved) f = proved_part(f);
    const auto in = core::first_reach(f, n_end - begin, kGridSeconds, /*strict=*/true);
    if (!in) return std::nullopt;
    const double there = from.value(static_cast<double>(*in) * kGridSeconds);
    if (side * there > -radius) return begin + *in;
    begin += *in;
    side = -side;
    if (begin < n_end)
      from = core::shifted(d, static_cast<double>(begin) * kGridSeconds,
                           static_cast<double>(n_end - begin) * kGridSeconds);
  }
  return std::nullopt;
}

// The first instant n in [1, n_end] at which a pair's link changes in R^d, from its
// coordinate differences d_q over a step of `steps` ns: f = ||d||^2 - radius^2 reaches 0
// (a link that is up goes) or -f becomes > 0 (one that is down comes). A square's
// rounding and error scale with the distances it spans, so a piece of the step whose
// differences span more than a few radii is first tested as a whole (its range, from the
// centred form, plus its error on the safe side clears it) and else halved, the models
// shifted to each half's start: near the radius f then spans about radius^2, not the
// square of the whole step's travel, and only the pieces near the ball are refined.
std::optional<std::int64_t> pair_change_in_space(const std::vector<core::TaylorModel>& d,
                                                 double radius, bool up, std::int64_t n_end,
                                                 std::int64_t begin, std::int64_t end,
                                                 bool proved) {
  const double h = static_cast<double>(end - begin) * kGridSeconds;
  core::TaylorModel f;
  double span = 0, at_end = 0;  // at_end: ||d||^2 at the piece's last instant
  for (const core::TaylorModel& x : d) {
    const core::TaylorModel y =
        begin == 0 ? x : core::shifted(x, static_cast<double>(begin) * kGridSeconds, h);
    span = std::max(span, y.magnitude(h));
    at_end += y.value(h) * y.value(h);
    f = core::linear_combination(f, 1.0, core::product(y, y, h), 1.0, h);
  }
  f.coef[0] -= radius * radius;
  if (end - begin <= 1 && span > 3 * radius) {
    // The pair moves more than the radius within this nanosecond: only its one grid
    // instant counts (what happens between two instants is no event), decided on the
    // distance itself, whose error is that of d and not |d| times it.
    if (end > n_end) return std::nullopt;
    const bool changed = up ? at_end >= radius * radius : at_end < radius * radius;
    return changed ? std::optional<std::int64_t>(end) : std::nullopt;
  }
  if (!up)
    for (int q = 0; q < f.terms; ++q) f.coef[q] = -f.coef[q];
  if (span <= 3 * radius) {
    if (proved) f = proved_part(f);
    const auto n = core::first_reach(f, std::min(end, n_end) - begin, kGridSeconds, /*strict=*/!up);
    return n ? std::optional<std::int64_t>(begin + *n) : std::nullopt;
  }
  const auto [lo, hi] = f.range(0.0, h);
  if (up ? hi + f.error < 0 : hi + f.error <= 0) return std::nullopt;  // f never reaches 0
  const std::int64_t mid = begin + (end - begin) / 2;
  if (auto n = pair_change_in_space(d, radius, up, n_end, begin, mid, proved)) return n;
  if (mid >= n_end) return std::nullopt;
  return pair_change_in_space(d, radius, up, n_end, mid, end, proved);
}

}  // namespace rescue::events
