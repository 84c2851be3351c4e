#include "odeint_reference.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include <boost/numeric/odeint.hpp>

namespace rescue::testing {
namespace {

namespace odeint = boost::numeric::odeint;
using nlohmann::json;
// [p, v], each axis by axis: coordinate a of agent i at [a * n + i] (true positions), velocity
// at [d * n + a * n + i]; with d = 1 this is [p_0 .. p_{n-1}, v_0 .. v_{n-1}].
using State = std::vector<double>;
using Signal = std::function<double(double)>;

constexpr double kMaxStep = 1e-3;        // s: the solver's step cap
constexpr int kScanIntervals = 16;       // a step is sampled at kScanIntervals + 1 points
constexpr double kEventTimeTol = 1e-13;  // s: width of a bisected crossing

struct Attack {
  bool replace;           // "replace" (else "additive")
  double start;           // s
  std::vector<Signal> u;  // per axis: acceleration as a function of s = t - start
};

struct Scenario {
  int dimension;                                      // d
  std::vector<double> position, velocity, formation;  // n * d, axis by axis as State
  double alpha, gamma, radius, horizon;
  std::vector<std::optional<Attack>> attacks;  // one slot per agent
};

// Throws for a part of the scenario format this reference does not model.
[[noreturn]] void unsupported(const std::string& what) {
  throw std::invalid_argument("proximity_reference: not supported: " + what);
}

// Reads a time in seconds rounded to the nearest nanosecond (model.md, "Time base").
double read_time(const json& value) {
  return std::round(value.get<double>() * 1e9) / 1e9;
}

// Refuses every key of `object` not in `allowed`.
void allow_only(const json& object, std::initializer_list<std::string> allowed,
                const std::string& where) {
  for (const auto& item : object.items())
    if (std::find(allowed.begin(), allowed.end(), item.key()) == allowed.end())
      unsupported(where + "." + item.key());
}

// Builds u(s) of one signal object (scenario.md, "Signals").
Signal parse_signal(const json& signal) {
  const auto kind = signal.at("kind").get<std::string>();
  if (kind == "constant") {
    const double value = signal.at("value").get<double>();
    return [value](double) { return value; };
  }
  if (kind == "ramp") {
    const double slope = signal.at("slope").get<double>(), offset = signal.value("offset", 0.0);
    return [=](double s) { return offset + slope * s; };
  }
  if (kind == "polynomial") {
    const auto coefficients = signal.at("coefficients").get<std::vector<double>>();
    return [coefficients](double s) {  // Horner, highest power first
      double u = 0;
      for (auto c = coefficients.rbegin(); c != coefficients.rend(); ++c) u = u * s + *c;
      return u;
    };
  }
  if (kind == "sinusoid") {
    const double amplitude = signal.at("amplitude").get<double>();
    const double omega = 2 * std::numbers::pi * signal.at("frequency").get<double>();
    const double phase = signal.value("phase", 0.0);
    return [=](double s) { return amplitude * std::sin(omega * s + phase); };
  }
  if (kind == "exponential") {
    const double amplitude = signal.at("amplitude").get<double>();
    const double rate = signal.at("rate").get<double>();
    return [=](double s) { return amplitude * std::exp(rate * s); };
  }
  if (kind == "sum" || kind == "product") {
    const bool sum = kind == "sum";
    std::vector<Signal> parts;
    for (const json& part : signal.at(sum ? "terms" : "factors"))
      parts.push_back(parse_signal(part));
    return [sum, parts](double s) {
      double u = sum ? 0 : 1;
      for (const Signal& part : parts) u = sum ? u + part(s) : u * part(s);
      return u;
    };
  }
  unsupported("signal kind \"" + kind + "\"");
}

// Throws for a team or attack that is not a valid scenario (scenario.schema.json).
[[noreturn]] void malformed(const std::string& what) {
  throw std::invalid_argument("proximity_reference: " + what);
}

// Reads n points of d coordinates, axis by axis (a number is a point when d = 1).
std::vector<double> read_points(const json& points, std::size_t n, int d, const std::string& key) {
  if (!points.is_array() || points.size() != n) malformed("agents." + key + ": need count entries");
  std::vector<double> out(n * d);
  for (std::size_t i = 0; i < n; ++i) {
    const json& entry = points[i];
    if (d == 1 && entry.is_number()) {
      out[i] = entry.get<double>();
      continue;
    }
    if (!entry.is_array() || entry.size() != static_cast<std::size_t>(d))
      malformed("agents." + key + ": need lists of agents.dimension numbers");
    for (int a = 0; a < d; ++a) out[a * n + i] = entry[a].get<double>();
  }
  return out;
}

// One signal per axis: a list of d signals, or one signal along the unit vector of
// "direction" (model.md, "Attacks"); with d = 1 a lone signal is the signal itself.
std::vector<Signal> read_attack_signals(const json& attack, int d) {
  const json& signal = attack.at("signal");
  std::vector<Signal> u;
  if (signal.is_array()) {
    if (attack.contains("direction")) malformed("attacks: a direction with one signal per axis");
    if (signal.size() != static_cast<std::size_t>(d))
      malformed("attacks: need agents.dimension signals");
    for (const json& axis : signal) u.push_back(parse_signal(axis));
    return u;
  }
  const Signal one = parse_signal(signal);
  if (!attack.contains("direction")) {
    if (d > 1) malformed("attacks: one signal needs a direction when agents.dimension > 1");
    return {one};
  }
  const auto direction = attack.at("direction").get<std::vector<double>>();
  if (direction.size() != static_cast<std::size_t>(d))
    malformed("attacks: need a direction of agents.dimension numbers");
  double norm = 0;
  for (const double w : direction) norm += w * w;
  norm = std::sqrt(norm);
  if (!(norm > 0)) malformed("attacks: a direction of zero length");
  for (const double w : direction)
    u.push_back([one, w = w / norm](double s) { return one(s) * w; });
  return u;
}

// Reads the supported part of a scenario; refuses whatever else would change the plant.
Scenario parse_scenario(const json& file) {
  allow_only(file,
             {"name", "description", "horizon", "seed", "agents", "control", "network", "attacks",
              "detector"},
             "(top level)");
  const json& network = file.at("network");
  allow_only(network, {"schedule", "packet_loss"}, "network");  // no modes, no DoS
  if (network.at("schedule").at("kind") != "proximity") unsupported("a non-proximity schedule");
  if (network.contains("packet_loss") && network.at("packet_loss").at("kind") != "none")
    unsupported("packet loss");
  if (file.contains("detector")) {
    const json& detector = file.at("detector");
    const auto kind = detector.at("kind").get<std::string>();
    const bool observers = kind == "two_hop" || kind == "one_hop";
    if (kind != "none" && !(observers && !detector.value("isolate", true)))
      unsupported("detector \"" + kind + "\" (isolating, or dp_msr)");
  }

  Scenario scenario;
  const json& agents = file.at("agents");
  allow_only(agents, {"count", "dimension", "position", "velocity", "formation"}, "agents");
  const auto count = agents.at("count").get<std::size_t>();
  const int d = scenario.dimension = agents.value("dimension", 1);
  if (d < 1 || d > 3) malformed("agents.dimension: need 1, 2 or 3");
  scenario.position = read_points(agents.at("position"), count, d, "position");
  scenario.velocity = read_points(agents.at("velocity"), count, d, "velocity");
  scenario.formation = agents.contains("formation")
                           ? read_points(agents.at("formation"), count, d, "formation")
                           : std::vector<double>(count * d, 0.0);
  scenario.alpha = file.at("control").at("alpha").get<double>();
  scenario.gamma = file.at("control").at("gamma").get<double>();
  scenario.radius = network.at("schedule").at("radius").get<double>();
  scenario.horizon = read_time(file.at("horizon"));

  scenario.attacks.resize(count);
  for (const json& attack : file.value("attacks", json::array())) {
    allow_only(attack, {"agent", "mode", "start", "signal", "direction"}, "attacks[]");
    const auto agent = attack.at("agent").get<std::size_t>();
    if (agent >= count || scenario.attacks[agent])
      throw std::invalid_argument("proximity_reference: attacks: bad or repeated agent");
    const auto mode = attack.at("mode").get<std::string>();
    if (mode != "replace" && mode != "additive") unsupported("attack mode \"" + mode + "\"");
    scenario.attacks[agent] =
        Attack{mode == "replace", read_time(attack.at("start")), read_attack_signals(attack, d)};
  }
  return scenario;
}

// The symmetric link set; linked[i][j] for i != j.
using Links = std::vector<std::vector<char>>;

// The link rule and its touching depth for n agents in R^d.
struct Proximity {
  int n, d;
  double radius, abs_tol, rel_tol;

  // The strict rule on true positions: |p_i - p_j| < radius on a line, else
  // ||p_i - p_j||^2 < radius^2 as the model states it (no square root to round).
  bool within(const State& x, int i, int j) const {
    if (d == 1) return std::abs(x[i] - x[j]) < radius;
    double squared = 0;
    for (int a = 0; a < d; ++a) {
      const double gap = x[a * n + i] - x[a * n + j];
      squared += gap * gap;
    }
    return squared < radius * radius;
  }

  // Whether pair {i, j} is past the radius, on the side `linked` does not say, by more than
  // the solver's tolerance on g = ||p_i - p_j|| - radius, abs_tol + rel_tol * max(radius,
  // ||p_i||, ||p_j||) (less is touching the radius). g is a distance, not its square, so that
  // the depth is in position units as the solver's tolerance is; as sqrt is monotone and
  // sqrt(fl(r^2)) = r, a departure is always on the other side of within() too.
  bool departed(const State& x, int i, int j, bool linked) const {
    double g, scale;
    if (d == 1) {
      g = std::abs(x[i] - x[j]) - radius;
      scale = std::max({radius, std::abs(x[i]), std::abs(x[j])});
    } else {
      double squared = 0, norm_i = 0, norm_j = 0;
      for (int a = 0; a < d; ++a) {
        const double pi = x[a * n + i], pj = x[a * n + j];
        squared += (pi - pj) * (pi - pj);
        norm_i += pi * pi;
        norm_j += pj * pj;
      }
      g = std::sqrt(squared) - radius;
      scale = std::max({radius, std::sqrt(norm_i), std::sqrt(norm_j)});
    }
    const double touch = abs_tol + rel_tol * scale;
    return linked ? g > touch : g < -touch;
  }
};

// p' = v, v' = protocol and/or attack, while the links and the acting attacks are fixed.
struct Dynamics {
  const Scenario& scenario;
  const std::vector<std::vector<int>>& neighbours;
  const std::vector<char>& attacking;  // attacker i's signal acts on this interval

  void operator()(const State& x, State& dxdt, double t) const {
    const std::size_t n = neighbours.size(), axes = x.size() / 2;  // axes = d * n
    const auto& f = scenario.formation;
    for (std::size_t a = 0; a < axes / n; ++a)  // every axis alike, on its own coordinates
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t k = a * n + i;
        double protocol = -scenario.gamma * x[axes + k];
        for (int j : neighbours[i]) {
          const std::size_t l = a * n + j;
          protocol -= scenario.alpha * ((x[k] - f[k]) - (x[l] - f[l]));
        }
        double acceleration = protocol;
        if (attacking[i]) {
          const Attack& attack = *scenario.attacks[i];
          const double u = attack.u[a](t - attack.start);
          acceleration = attack.replace ? u : protocol + u;
        }
        dxdt[k] = x[axes + k];
        dxdt[axes + k] = acceleration;
      }
  }
};

struct Crossing {
  double time;
  int i, j;
};

// The earliest change of side of any pair in [t0, end] of the stepper's last step, if any:
// samples the dense output; for each pair that departed at some sample, bisects the
// sampled interval in which it first crossed to the other side.
template <class DenseStepper>
std::optional<Crossing> first_crossing(const DenseStepper& stepper, double t0, double end,
                                       const Links& links, const Proximity& proximity) {
  const int n = proximity.n;
  std::vector<double> times(kScanIntervals + 1);
  std::vector<State> samples(kScanIntervals + 1, State(2 * proximity.d * n));
  for (int k = 0; k <= kScanIntervals; ++k) {
    times[k] = k == kScanIntervals ? end : t0 + (end - t0) * k / kScanIntervals;
    stepper.calc_state(times[k], samples[k]);
  }
  std::optional<Crossing> first;
  State x(2 * proximity.d * n);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const bool linked = links[i][j];
      int departs = 0;  // the first sample past the touching depth
      while (departs <= kScanIntervals && !proximity.departed(samples[departs], i, j, linked))
        ++departs;
      if (departs > kScanIntervals) continue;
      int crossed = 0;  // the first sample strictly on the other side (<= departs)
      while (crossed < departs && proximity.within(samples[crossed], i, j) == linked) ++crossed;
      double lo = times[crossed == 0 ? 0 : crossed - 1], hi = times[crossed];
      if (first && lo >= first->time) continue;  // cannot come first
      while (hi - lo > kEventTimeTol) {
        const double mid = lo + (hi - lo) / 2;
        if (mid <= lo || mid >= hi) break;
        stepper.calc_state(mid, x);
        (proximity.within(x, i, j) == linked ? lo : hi) = mid;
      }
      if (!first || hi < first->time) first = Crossing{hi, i, j};
    }
  return first;
}

// Each agent's current neighbours, ascending.
std::vector<std::vector<int>> neighbour_lists(const Links& links) {
  std::vector<std::vector<int>> neighbours(links.size());
  for (std::size_t i = 0; i < links.size(); ++i)
    for (std::size_t j = 0; j < links.size(); ++j)
      if (links[i][j]) neighbours[i].push_back(static_cast<int>(j));
  return neighbours;
}

}  // namespace

ReferenceRun proximity_reference(const json& file, double abs_tol, double rel_tol) {
  if (!(abs_tol > 0 && rel_tol >= 0))
    throw std::invalid_argument("proximity_reference: need abs_tol > 0 and rel_tol >= 0");
  const Scenario scenario = parse_scenario(file);
  const int d = scenario.dimension, n = static_cast<int>(scenario.position.size()) / d;
  const Proximity proximity{n, d, scenario.radius, abs_tol, rel_tol};
  State x(2 * d * n);
  std::copy(scenario.position.begin(), scenario.position.end(), x.begin());
  std::copy(scenario.velocity.begin(), scenario.velocity.end(), x.begin() + d * n);
  Links links(n, std::vector<char>(n, 0));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) links[i][j] = i != j && proximity.within(x, i, j);

  std::vector<double> breakpoints{scenario.horizon};  // attack starts inside (0, horizon)
  for (const auto& attack : scenario.attacks)
    if (attack && attack->start > 0 && attack->start < scenario.horizon)
      breakpoints.push_back(attack->start);
  std::sort(breakpoints.begin(), breakpoints.end());

  ReferenceRun run;
  run.dimension = d;
  double t = 0, dt = kMaxStep / 16;
  for (const double stop : breakpoints) {
    while (t < stop) {  // one pass per interval with fixed links and attacks
      std::vector<char> attacking(n);
      for (int i = 0; i < n; ++i)
        attacking[i] = scenario.attacks[i] && scenario.attacks[i]->start <= t;
      const auto neighbours = neighbour_lists(links);
      const Dynamics dynamics{scenario, neighbours, attacking};
      auto stepper = odeint::make_dense_output(abs_tol, rel_tol, kMaxStep,
                                               odeint::runge_kutta_dopri5<State>());
      stepper.initialize(x, t, std::min(dt, kMaxStep));
      while (true) {
        const auto [t0, t1] = stepper.do_step(dynamics);
        dt = stepper.current_time_step();
        const double end = std::min(t1, stop);
        if (const auto crossing = first_crossing(stepper, t0, end, links, proximity)) {
          stepper.calc_state(crossing->time, x);
          t = crossing->time;
          const bool up = !links[crossing->i][crossing->j];
          links[crossing->i][crossing->j] = links[crossing->j][crossing->i] = up;
          if (t < scenario.horizon) run.events.push_back({t, crossing->i, crossing->j, up});
          break;
        }
        if (t1 >= stop) {
          stepper.calc_state(stop, x);
          t = stop;
          break;
        }
      }
    }
  }
  run.position.assign(x.begin(), x.begin() + d * n);
  run.velocity.assign(x.begin() + d * n, x.end());
  return run;
}

}  // namespace rescue::testing
