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
using State = std::vector<double>;  // [p_0 .. p_{n-1}, v_0 .. v_{n-1}], true positions
using Signal = std::function<double(double)>;

constexpr double kMaxStep = 1e-3;        // s: the solver's step cap
constexpr int kScanIntervals = 16;       // a step is sampled at kScanIntervals + 1 points
constexpr double kEventTimeTol = 1e-13;  // s: width of a bisected crossing

struct Attack {
  bool replace;  // "replace" (else "additive")
  double start;  // s
  Signal u;      // acceleration as a function of s = t - start
};

struct Scenario {
  std::vector<double> position, velocity, formation;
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
  allow_only(agents, {"count", "position", "velocity", "formation"}, "agents");
  const auto count = agents.at("count").get<std::size_t>();
  scenario.position = agents.at("position").get<std::vector<double>>();
  scenario.velocity = agents.at("velocity").get<std::vector<double>>();
  scenario.formation = agents.contains("formation")
                           ? agents.at("formation").get<std::vector<double>>()
                           : std::vector<double>(count, 0.0);
  if (scenario.position.size() != count || scenario.velocity.size() != count ||
      scenario.formation.size() != count)
    throw std::invalid_argument("proximity_reference: agents: arrays must have count entries");
  scenario.alpha = file.at("control").at("alpha").get<double>();
  scenario.gamma = file.at("control").at("gamma").get<double>();
  scenario.radius = network.at("schedule").at("radius").get<double>();
  scenario.horizon = read_time(file.at("horizon"));

  scenario.attacks.resize(count);
  for (const json& attack : file.value("attacks", json::array())) {
    const auto agent = attack.at("agent").get<std::size_t>();
    if (agent >= count || scenario.attacks[agent])
      throw std::invalid_argument("proximity_reference: attacks: bad or repeated agent");
    const auto mode = attack.at("mode").get<std::string>();
    if (mode != "replace" && mode != "additive") unsupported("attack mode \"" + mode + "\"");
    scenario.attacks[agent] =
        Attack{mode == "replace", read_time(attack.at("start")), parse_signal(attack.at("signal"))};
  }
  return scenario;
}

// The symmetric link set; linked[i][j] for i != j.
using Links = std::vector<std::vector<char>>;

// The strict proximity rule, on true positions.
bool within_radius(const State& x, int i, int j, double radius) {
  return std::abs(x[i] - x[j]) < radius;
}

// Whether pair {i, j} is past the radius, on the side `linked` does not say, by more
// than the solver's tolerance (less is touching the radius).
bool departed(const State& x, int i, int j, bool linked, double radius, double abs_tol,
              double rel_tol) {
  const double g = std::abs(x[i] - x[j]) - radius;
  const double touch = abs_tol + rel_tol * std::max({radius, std::abs(x[i]), std::abs(x[j])});
  return linked ? g > touch : g < -touch;
}

// p' = v, v' = protocol and/or attack, while the links and the acting attacks are fixed.
struct Dynamics {
  const Scenario& scenario;
  const std::vector<std::vector<int>>& neighbours;
  const std::vector<char>& attacking;  // attacker i's signal acts on this interval

  void operator()(const State& x, State& dxdt, double t) const {
    const std::size_t n = scenario.position.size();
    const auto& f = scenario.formation;
    for (std::size_t i = 0; i < n; ++i) {
      double protocol = -scenario.gamma * x[n + i];
      for (int j : neighbours[i]) protocol -= scenario.alpha * ((x[i] - f[i]) - (x[j] - f[j]));
      double acceleration = protocol;
      if (attacking[i]) {
        const Attack& attack = *scenario.attacks[i];
        const double u = attack.u(t - attack.start);
        acceleration = attack.replace ? u : protocol + u;
      }
      dxdt[i] = x[n + i];
      dxdt[n + i] = acceleration;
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
                                       const Links& links, double radius, double abs_tol,
                                       double rel_tol) {
  const int n = static_cast<int>(links.size());
  std::vector<double> times(kScanIntervals + 1);
  std::vector<State> samples(kScanIntervals + 1, State(2 * n));
  for (int k = 0; k <= kScanIntervals; ++k) {
    times[k] = k == kScanIntervals ? end : t0 + (end - t0) * k / kScanIntervals;
    stepper.calc_state(times[k], samples[k]);
  }
  std::optional<Crossing> first;
  State x(2 * n);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const bool linked = links[i][j];
      int departs = 0;  // the first sample past the touching depth
      while (departs <= kScanIntervals &&
             !departed(samples[departs], i, j, linked, radius, abs_tol, rel_tol))
        ++departs;
      if (departs > kScanIntervals) continue;
      int crossed = 0;  // the first sample strictly on the other side (<= departs)
      while (within_radius(samples[crossed], i, j, radius) == linked) ++crossed;
      double lo = times[crossed == 0 ? 0 : crossed - 1], hi = times[crossed];
      if (first && lo >= first->time) continue;  // cannot come first
      while (hi - lo > kEventTimeTol) {
        const double mid = lo + (hi - lo) / 2;
        if (mid <= lo || mid >= hi) break;
        stepper.calc_state(mid, x);
        (within_radius(x, i, j, radius) == linked ? lo : hi) = mid;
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
  const int n = static_cast<int>(scenario.position.size());
  State x(2 * n);
  std::copy(scenario.position.begin(), scenario.position.end(), x.begin());
  std::copy(scenario.velocity.begin(), scenario.velocity.end(), x.begin() + n);
  Links links(n, std::vector<char>(n, 0));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) links[i][j] = i != j && within_radius(x, i, j, scenario.radius);

  std::vector<double> breakpoints{scenario.horizon};  // attack starts inside (0, horizon)
  for (const auto& attack : scenario.attacks)
    if (attack && attack->start > 0 && attack->start < scenario.horizon)
      breakpoints.push_back(attack->start);
  std::sort(breakpoints.begin(), breakpoints.end());

  ReferenceRun run;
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
        if (const auto crossing =
                first_crossing(stepper, t0, end, links, scenario.radius, abs_tol, rel_tol)) {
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
  run.position.assign(x.begin(), x.begin() + n);
  run.velocity.assign(x.begin() + n, x.end());
  return run;
}

}  // namespace rescue::testing
