// An independent reference solution for proximity-switching scenarios, for tests.
//
// What it solves (docs/model.md, "Agents and protocol", "Attacks", "Switching"): N double
// integrators in R^d (agents.dimension d = 1, 2 or 3), p_i' = v_i, every axis a alike with
//     v_i,a' = -alpha * sum_{j in N_i(t)} (p~_i,a - p~_j,a) - gamma * v_i,a,   p~ = p - formation,
// which an attacker replaces on every axis by u_a(t - start) ("replace") or adds u_a(t - start)
// to ("additive") from its start on; u is one signal per axis, or one signal times the unit
// vector of "direction". N_i(t) holds the agents j with ||p_i - p_j|| < radius (strict,
// Euclidean, true positions; compared as |p_i - p_j| < radius for d = 1 and as
// ||p_i - p_j||^2 < radius^2 otherwise); the links at t = 0 come from p(0). Times read from the
// file are rounded to the nanosecond, as the simulator reads them.
//
// Method: the embedded Runge-Kutta pair of J. R. Dormand and P. J. Prince, "A family of
// embedded Runge-Kutta formulae", J. Comput. Appl. Math. 6 (1980) 19-26, with step-size
// control and dense output from Boost.Odeint (K. Ahnert and M. Mulansky, "Odeint -
// solving ordinary differential equations in C++", AIP Conf. Proc. 1389 (2011) 1586-1589;
// runge_kutta_dopri5, make_dense_output), on all 2 d N coordinates at once, steps of at most
// 1 ms. After each accepted step every pair's g = ||p_i - p_j|| - radius is sampled on the dense
// output at 17 equally spaced points of the step; a change of side against the current link state
// is bisected to 1e-13 s, the earliest change over all pairs becomes a link event, and the
// integration restarts at it with the new links. A departure to the other side by no more than
// the solver's tolerance (abs_tol + rel_tol * max(radius, ||p_i||, ||p_j||)) counts as touching
// the radius: no event (a tangent pass, or a pair moving together at the radius). Attack starts
// and the horizon are breakpoints at which the integration restarts exactly. The d = 1 arithmetic
// is that of a line (no squares, no square roots), so a scenario on one axis of R^d gives the
// d = 1 events and coordinates up to round-off. Accuracy: about 1e-10 on positions and event
// times for unit-scale motion over a few seconds; round-off in the ~1000 steps per second sets a
// floor (about 5e-10 for a 125 m/s, 200 Hz attacker over 1 s). No production code (core/,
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
  int dimension = 1;                       // d, agents.dimension
  // At the horizon, d * n each, axis by axis as the scenario's arrays are read: axis a of
  // agent i at [a * n + i] (so with d = 1, agent i at [i]); true positions (with offsets).
  std::vector<double> position, velocity;
};

// Integrates a scenario (scenario.md JSON) to its horizon; throws std::invalid_argument
// for a malformed team or attack, and for anything outside proximity switching with attacks
// (DoS, packet loss, isolation, DP-MSR, other schedules, feedback, zda and samples signals).
ReferenceRun proximity_reference(const nlohmann::json& scenario, double abs_tol = 1e-12,
                                 double rel_tol = 1e-12);

}  // namespace rescue::testing
