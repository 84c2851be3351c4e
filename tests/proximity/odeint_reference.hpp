// An independent reference solution for proximity-switching scenarios, for tests.
//
// What it solves (docs/model.md, "Agents and protocol", "Attacks", "Switching"): N double
// integrators on a line, p_i' = v_i, with the protocol
//     v_i' = -alpha * sum_{j in N_i(t)} (p~_i - p~_j) - gamma * v_i,   p~ = p - formation,
// which an attacker replaces by u(t - start) ("replace") or adds u(t - start) to
// ("additive") from its start on. N_i(t) holds the agents j with |p_i - p_j| < radius
// (strict, true positions); the links at t = 0 come from p(0). Times read from the file
// are rounded to the nanosecond, as the simulator reads them.
//
// Method: the embedded Runge-Kutta pair of J. R. Dormand and P. J. Prince, "A family of
// embedded Runge-Kutta formulae", J. Comput. Appl. Math. 6 (1980) 19-26, with step-size
// control and dense output from Boost.Odeint (K. Ahnert and M. Mulansky, "Odeint -
// solving ordinary differential equations in C++", AIP Conf. Proc. 1389 (2011) 1586-1589;
// runge_kutta_dopri5, make_dense_output), steps of at most 1 ms. After each accepted step every
// pair's g = |p_i - p_j| - radius is sampled on the dense output at 17 equally spaced points of the
// step; a change of side against the current link state is bisected to 1e-13 s, the earliest change
// over all pairs becomes a link event, and the integration restarts at it with the new links. A
// departure to the other side by no more than the solver's tolerance (abs_tol + rel_tol *
// max(radius, |p_i|, |p_j|)) counts as touching the radius: no event. Attack starts and the horizon
// are breakpoints at which the integration restarts exactly. Accuracy: about 1e-10 on positions and
// event times for unit-scale motion over a few seconds; round-off in the ~1000 steps per second
// sets a floor (about 5e-10 for a 125 m/s, 200 Hz attacker over 1 s). No production code (core/,
// events/, detectors/, experiments/) is used.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

namespace rescue::testing {

struct ReferenceLinkEvent {
  double time;  // s
  int i, j;     // i < j
  bool up;      // true: the link appears; false: it disappears
};

struct ReferenceRun {
  std::vector<ReferenceLinkEvent> events;  // in time order, all before the horizon
  std::vector<double> position, velocity;  // at the horizon; true positions (with offsets)
};

// Integrates a scenario (scenario.md JSON) to its horizon; throws std::invalid_argument
// for anything outside proximity switching with attacks (DoS, packet loss, isolation,
// DP-MSR, other schedules, feedback, zda and samples signals).
ReferenceRun proximity_reference(const nlohmann::json& scenario, double abs_tol = 1e-12,
                                 double rel_tol = 1e-12);

}  // namespace rescue::testing
