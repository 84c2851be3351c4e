// The "attacks" part of a scenario: who attacks, how, and with which signal.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>

#include "core/input_error.hpp"
#include "experiments/scenario/parts.hpp"
#include "experiments/scenario/scenario.hpp"
#include "experiments/scenario/signal_kinds.hpp"
#include "experiments/scenario/zda.hpp"

namespace rescue::experiments {

core::Samples parse_samples_csv(const std::string& text, const std::string& file) {
  const std::filesystem::path path(file);
  std::istringstream in(text);
  core::Samples s;
  std::string line;
  int row = 0;
  auto fail = [&](const std::string& what) {
    throw core::InputError(path.string(), "line " + std::to_string(row), what);
  };
  // One plain decimal number, the whole of `text`: strtod must consume it all, and only
  // decimal characters may be there (strtod also reads 0x1p3, inf and nan, which a JSON
  // number cannot spell and the format does not allow).
  auto number = [&](const std::string& text, const char* what) {
    const char* begin = text.c_str();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(begin, &end);
    if (text.empty() || end != begin + text.size() ||
        std::isspace(static_cast<unsigned char>(text[0])))
      fail(std::string("expected a number for the ") + what + ", got \"" + text + "\"");
    if (text.find_first_not_of("0123456789.eE+-") != std::string::npos)
      fail(std::string("expected a number for the ") + what + ", got \"" + text +
           "\" (plain decimal numbers only, as in JSON: no hexadecimal, inf or nan)");
    return v;
  };
  events::Time previous = -1;
  while (std::getline(in, line)) {
    ++row;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (row == 1 && line == "time,value") continue;
    const auto comma = line.find(',');
    if (comma == std::string::npos || line.find(',', comma + 1) != std::string::npos)
      fail("expected exactly two fields \"time,value\", got \"" + line + "\"");
    const double t = number(line.substr(0, comma), "time");
    const double v = number(line.substr(comma + 1), "value");
    if (!(t >= 0)) fail("expected a time >= 0, got " + line.substr(0, comma));
    if (const char* problem = events::off_grid(t))
      fail(std::string(problem) + ", got " + line.substr(0, comma) + " s");
    if (t > kMaxHorizon)
      fail("expected a time of at most the horizon limit (1e6 s), got " + line.substr(0, comma));
    if (!std::isfinite(v) || std::abs(v) > kMaxMagnitude)
      fail("expected a finite value of magnitude at most 1e12, got " + line.substr(comma + 1));
    const events::Time ns = events::from_seconds(t);
    if (ns <= previous)
      fail(previous == ns ? "expected strictly increasing times: this one falls on the same "
                            "nanosecond as the row before"
                          : "expected strictly increasing times");
    previous = ns;
    s.times.push_back(t);
    s.values.push_back(v);
  }
  if (s.times.empty())
    throw core::InputError(path.string(), "", "expected at least one \"time,value\" row");
  return s;
}

}  // namespace rescue::experiments

namespace rescue::experiments::detail {

namespace {

// The sample times of every samples signal in s (inside sums and products too).
void sample_times(const core::Signal& s, std::vector<const std::vector<double>*>& out) {
  if (const auto* x = std::get_if<core::Samples>(&s.kind)) out.push_back(&x->times);
  if (const auto* x = std::get_if<core::Sum>(&s.kind))
    for (const auto& t : x->terms) sample_times(t, out);
  if (const auto* x = std::get_if<core::Product>(&s.kind))
    for (const auto& f : x->factors) sample_times(f, out);
}

// signal * factor, as a signal.
core::Signal scaled(core::Signal signal, double factor) {
  return core::Signal{core::Product{{core::Signal{core::Polynomial{{factor}}}, std::move(signal)}}};
}

// The unit vector of an attack's "direction" (d numbers, not all zero).
std::vector<double> read_direction(const JsonReader& r, int d) {
  if (!r.json().is_array() || r.json().size() != static_cast<std::size_t>(d))
    r.fail("expected a direction of " + std::to_string(d) + " numbers (agents.dimension is " +
           std::to_string(d) + ")");
  std::vector<double> u(d);
  double top = 0;
  for (int a = 0; a < d; ++a) {
    u[a] = r[a].number(-kMaxMagnitude, kMaxMagnitude);
    top = std::max(top, std::abs(u[a]));
  }
  if (!(top > 0)) r.fail("expected a direction of non-zero length");
  double norm = 0;  // of u / top: no underflow for [1e-200, 0]
  for (double& x : u) {
    x /= top;
    norm += x * x;
  }
  norm = std::sqrt(norm);
  for (double& x : u) x /= norm;
  return u;
}

// One law (not a zda) along the unit vector u: each axis's signals scaled by u_a.
std::vector<events::AttackLaw> along(const events::AttackLaw& law, const std::vector<double>& u) {
  std::vector<events::AttackLaw> out;
  for (double w : u) {
    if (const auto* s = std::get_if<core::Signal>(&law)) {
      out.emplace_back(scaled(*s, w));
    } else {
      events::Feedback f = std::get<events::Feedback>(law);
      f.position = scaled(f.position, w);
      f.velocity = scaled(f.velocity, w);
      f.feedforward = scaled(f.feedforward, w);
      out.emplace_back(std::move(f));
    }
  }
  return out;
}

}  // namespace

double segment_events(const events::AttackSpec& a) {
  std::vector<const std::vector<double>*> times;
  for (const auto& law : a.laws) {
    if (const auto* s = std::get_if<core::Signal>(&law)) {
      sample_times(*s, times);
    } else {
      const auto& f = std::get<events::Feedback>(law);
      for (const auto* s : {&f.position, &f.velocity, &f.feedforward}) sample_times(*s, times);
    }
  }
  // The same file on several axes (a direction) is one set of breakpoints; distinct files
  // are counted apart (an upper bound on their union).
  double n = 0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    bool repeated = false;
    for (std::size_t q = 0; q < k && !repeated; ++q) repeated = *times[q] == *times[k];
    if (!repeated)
      n += static_cast<double>(
          std::count_if(times[k]->begin(), times[k]->end(), [](double t) { return t > 0; }));
  }
  return n;
}

std::vector<events::AttackSpec> read_attacks(const JsonReader& r,
                                             const std::filesystem::path& base_dir,
                                             const events::SimulationSpec& spec,
                                             std::vector<ZdaUse>* zda) {
  const double horizon = events::to_seconds(spec.horizon);
  const int d = spec.dimension;
  const std::size_t n = r.size(0, static_cast<std::size_t>(spec.agents()));
  std::vector<events::AttackSpec> out;
  std::vector<int> owner(spec.agents(), -1);
  double segments = 0;  // sampled-signal events so far (segment_events)
  const SignalContext context{base_dir, static_cast<int>(spec.topology.modes.size())};
  // A signal or a feedback law (per axis, zda is refused by the registry).
  auto attack_law = [](SignalLaw law) -> events::AttackLaw {
    if (auto* f = std::get_if<events::Feedback>(&law)) return std::move(*f);
    return std::get<core::Signal>(std::move(law));
  };
  for (std::size_t k = 0; k < n; ++k) {
    const JsonReader a = r[k];
    a.allow_only({"agent", "mode", "start", "signal", "direction"});
    events::AttackSpec at;
    at.agent = static_cast<int>(a.at("agent").integer(0, spec.agents() - 1));
    if (owner[at.agent] >= 0)
      a.at("agent").fail("agent " + std::to_string(at.agent) + " already attacks in " + r.path() +
                         "[" + std::to_string(owner[at.agent]) +
                         "]; combine its signals with a \"sum\"");
    owner[at.agent] = static_cast<int>(k);
    at.mode = a.at("mode").one_of({"additive", "replace"}) == "additive"
                  ? core::AttackMode::additive
                  : core::AttackMode::replace;
    at.start = read_time(a.at("start"), horizon);
    const JsonReader sig = a.at("signal");
    if (sig.json().is_array()) {  // one signal per axis
      if (a.has("direction"))
        a.at("direction").fail("expected no direction with one signal per axis");
      sig.size(static_cast<std::size_t>(d), static_cast<std::size_t>(d));
      for (int q = 0; q < d; ++q)
        at.laws.push_back(attack_law(read_signal_law(sig[q], SignalPlace::axis, context)));
      const auto* f0 = std::get_if<events::Feedback>(&at.laws[0]);
      for (int q = 1; q < d; ++q) {
        const auto* f = std::get_if<events::Feedback>(&at.laws[q]);
        if (!f0 != !f || (f && (f->kp != f0->kp || f->kv != f0->kv)))
          sig[q].fail(
              "expected the same kind of law on every axis, and for \"feedback\" the same kp "
              "and kv as " +
              sig[0].path());
      }
    } else {
      std::optional<std::vector<double>> u;
      if (auto dir = a.find("direction")) u = read_direction(*dir, d);
      if (!u && d > 1)
        sig.fail("expected a list of " + std::to_string(d) +
                 " signals (one per axis), or one signal with the attack's \"direction\" "
                 "(agents.dimension is " +
                 std::to_string(d) + ")");
      SignalLaw whole = read_signal_law(sig, SignalPlace::whole, context);
      if (const auto* request = std::get_if<ZdaRequest>(&whole)) {
        zda->push_back({k, *request, sig, u.value_or(std::vector<double>{1.0})});
        // built once the detector is known
        at.laws.assign(1, core::Signal{core::Polynomial{{0.0}}});
      } else {
        const events::AttackLaw law = attack_law(std::move(whole));
        at.laws.push_back(law);
        if (u && d > 1)
          at.direction = *u;
        else if (u && (*u)[0] != 1.0)
          at.laws = along(law, *u);  // [-1] on the line; [1] is the signal itself
      }
    }
    // Refused at the first attack past the limit, before more files are read.
    segments += segment_events(at);
    if (segments > kMaxScheduledEvents)
      a.at("signal").fail(
          "the attacks' samples files give more than 2e8 segment changes up to here (each "
          "sample time after 0 is an event, attack_segment; the limit of events per run is 2e8): "
          "use fewer rows or fewer sampled attacks");
    out.push_back(std::move(at));
  }
  return out;
}

}  // namespace rescue::experiments::detail
