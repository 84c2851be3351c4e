#pragma once
// Root isolation on closed-form trajectories (witness functions, Drake-style).
#include <functional>
#include <optional>

namespace rescue::core {

// First t in (a, b] where f changes sign from its sign at a, found by scanning
// `pieces` equal sub-intervals for a sign change and refining the first with
// TOMS 748 (Boost.Math) to `tolerance` in t. Precondition: f(a) != 0, a < b.
// A double root inside one piece (touching without crossing) is not detected.
std::optional<double> first_sign_change(const std::function<double(double)>& f, double a, double b,
                                        int pieces, double tolerance);

// The root of f in [a, b] given f(a), f(b) of opposite signs (TOMS 748, Boost.Math).
double bracketed_root(const std::function<double(double)>& f, double a, double b, double fa,
                      double fb, double tolerance);

}  // namespace rescue::core
