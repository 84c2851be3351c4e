// The "attacks" part of a scenario: who attacks, how, and with which signal.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <optional>
#include <sstream>
#include <string_view>

#include "core/input_error.hpp"
#include "experiments/scenario/parts.hpp"
#include "experiments/scenario/scenario.hpp"
#include "experiments/scenario/signal_kinds.hpp"
#include "experiments/scenario/zda.hpp"

namespace rescue::experiments {

core::Samples parse_samples_csv(const std::string& text, const std::string& file) {
  const std::filesystem::path path(file);
  core::Samples s;
  const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  s.times.reserve(lines);
  s.values.reserve(lines);
  int row = 0;
  auto fail = [&](const std::string& what) {
    throw core::InputError(path.string(), "line " + std::to_string(row), what);
  };
  // One plain decimal number, the whole of `field`: strtod must consume it all (it stops
  // at the comma or the line's end after it), and only decimal characters may be there
  // (strtod also reads 0x1p3, inf and nan, which a JSON number cannot spell and the
  // format does not allow).
  auto number = [&](std::string_view field, const char* what) {
    char* end = nullptr;
    const double v = std::strtod(field.data(), &end);
    if (field.empty() || end != field.data() + field.size() ||
        std::isspace(static_cast<unsigned char>(field[0])))
      fail(std::string("expected a number for the ") + what + ", got \"" + std::string(field) +
           "\"");
    if (field.find_first_not_of("0123456789.eE+-") != std::string_view::npos)
      fail(std::string("expected a number for the ") + what + ", got \"" + std::string(field) +
           "\" (plain decimal numbers only, as in JSON: no hexadecimal, inf or nan)");
    return v;
  };
  events::Time previous = -1;
  for (std::size_t from = 0; from < text.size();) {  // one line at a time, as getline cuts them
    const std::size_t newline = std::min(text.find('\n', from), text.size());
    std::string_view line(text.data() + from, newline - from);
    from = newline + 1;
    ++row;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || line[0] == '#') continue;
    if (row == 1 && line == "time,value") continue;
    const auto comma = line.find(',');
    if (comma == std::string_view::npos || line.find(',', comma + 1) != std::string_view::npos)
      fail("expected exactly two fields \"time,value\", got \"" + std::string(line) + "\"");
    const std::string_view time = line.substr(0, comma), value = line.substr(comma + 1);
    const double t = number(time, "time");
    const double v = number(value, "value");
    if (!(t >= 0)) fail("expected a time >= 0, got " + std::string(time));
    if (const char* problem = events::off_grid(t))
      fail(std::string(problem) + ", got " + std::string(time) + " s");
    if (t > kMaxHorizon)
      fail("expected a time of at most the horizon limit (1e6 s), got " + std::string(time));
    if (!std::isfinite(v) || std::abs(v) > kMaxMagnitude)
      fail("expected a finite value of magnitude at most 1e12, got " + std::string(value));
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

// Every samples file the attacks at r name, counted before any attack is read: a naming
// that takes the run past the event limit is refused before the samples of the namings
// before it are copied into their attacks. What the reading will refuse anyway (a bad
// file, a malformed signal) ends the count, for the reading to report in file order.
void count_sampled_events(const JsonReader& r, const SignalContext& context) {
  SamplesRead count;  // the files read here stay in context's; only the count is its own
  std::function<bool(const JsonReader&)> walk = [&](const JsonReader& s) {
    const nlohmann::json& j = s.json();
    if (j.is_array())
      for (std::size_t k = 0; k < j.size(); ++k)
        if (!walk(s[k])) return false;
    if (!j.is_object()) return true;
    const auto kind = j.find("kind"), file = j.find("file");
    if (kind != j.end() && *kind == "samples" && file != j.end() && file->is_string()) {
      const JsonReader f = s.at("file");
      try {
        count.count(context.samples->file(f, context.files), f);
      } catch (const core::InputError& e) {
        if (count.segments <= kMaxScheduledEvents) return false;  // the file's own mistake
        throw;
      }
    }
    for (const auto& [key, v] : j.items())
      if (v.is_structured() && !walk(s.at(key.c_str()))) return false;
    return true;
  };
  if (r.json().is_array()) walk(r);
}

}  // namespace

std::vector<events::AttackSpec> read_attacks(const JsonReader& r, const InputFiles& files,
                                             const events::SimulationSpec& spec,
                                             std::vector<ZdaUse>* zda, double* segments) {
  const double horizon = events::to_seconds(spec.horizon);
  const int d = spec.dimension;
  const std::size_t n = r.size(0, static_cast<std::size_t>(spec.agents()));
  std::vector<events::AttackSpec> out;
  std::vector<int> owner(spec.agents(), -1);
  const SignalContext context{files, static_cast<int>(spec.topology.modes.size())};
  count_sampled_events(r, context);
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
        events::AttackLaw law = attack_law(std::move(whole));
        if (u && d == 1 && (*u)[0] != 1.0) {
          at.laws = along(law, *u);  // [-1] on the line; [1] is the signal itself
        } else {
          if (u && d > 1) at.direction = *u;
          at.laws.push_back(std::move(law));
        }
      }
    }
    out.push_back(std::move(at));
  }
  *segments = context.samples->segments;
  return out;
}

}  // namespace rescue::experiments::detail
