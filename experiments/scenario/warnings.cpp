// Warnings about a loaded scenario (docs/scenario.md, "Warnings"): values the loader
// accepts that most likely do not say what was meant, mostly times given in another unit
// than seconds. Each names the value's JSON path and what the run will do with it.
#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "detectors/kinds.hpp"
#include "experiments/scenario/parts.hpp"
#include "graph/connectivity.hpp"

namespace rescue::experiments::detail {
namespace {

using Warnings = std::vector<core::InputWarning>;

std::string seconds(double s) {
  char text[40];
  std::snprintf(text, sizeof text, "%g s", s);
  return text;
}

// " (times are in seconds: was 0.5 s (500 ms) meant?)": a time of a second or more read
// as milliseconds; nothing for a shorter one, which nobody writes in milliseconds.
std::string milliseconds_meant(double s) {
  if (s < 1) return "";
  char text[80];
  std::snprintf(text, sizeof text, " (times are in seconds: was %g s (%g ms) meant?)", s / 1000, s);
  return text;
}

void warn(Warnings& out, const JsonReader& at, const std::string& message) {
  out.push_back({at.file(), at.path(), message});
}

// A periodic schedule whose dwell times reach the horizon before its last mode.
void dwell_past_horizon(const JsonReader& network, const events::SimulationSpec& spec,
                        Warnings& out) {
  const auto& t = spec.topology;
  if (t.kind != events::TopologySpec::Kind::periodic || t.modes.size() < 2) return;
  const std::size_t last = t.modes.size() - 1;
  events::Time elapsed = 0;
  for (std::size_t k = 0; k < last; ++k) {
    elapsed += t.dwell[k];
    if (elapsed < spec.horizon) continue;
    const JsonReader dwell = network.at("schedule").at("dwell")[k];
    const double horizon = events::to_seconds(spec.horizon), d = events::to_seconds(t.dwell[k]);
    const std::string unused =
        k + 1 == last ? "mode " + std::to_string(last) + " is"
                      : "modes " + std::to_string(k + 1) + " to " + std::to_string(last) + " are";
    warn(out, dwell,
         k == 0 ? seconds(d) + " is not shorter than the horizon (" + seconds(horizon) +
                      "), so the topology never switches: mode 0 holds all run and " + unused +
                      " never used" + milliseconds_meant(d)
                : "the dwell times up to here add up to " + seconds(events::to_seconds(elapsed)) +
                      ", not shorter than the horizon (" + seconds(horizon) + "), so " + unused +
                      " never used" + milliseconds_meant(d));
    return;
  }
}

// The detector's periods, threshold and noise, as its parameters declare them.
class DefenceValues : public detectors::ParameterVisitor {
 public:
  struct Period {
    std::string key;
    events::Time period;
  };
  std::vector<Period> periods;
  std::optional<detectors::Threshold> threshold_value;
  std::string threshold_key, noise_key;
  double noise_std = 0;

  void number(const char*, double&, const core::Rule&) override {}
  void integer(const char*, int&, const core::Rule&) override {}
  void boolean(const char*, bool&, const core::Rule&) override {}
  void agent_ids(const char*, std::vector<int>&, const core::Rule&) override {}
  void duration(const char* key, std::int64_t& ns, const core::Rule&) override {
    periods.push_back({key, ns});
  }
  void threshold(const char* key, detectors::Threshold& value, const core::Rule&) override {
    threshold_value = value;
    threshold_key = key;
  }
  void noise(const char* key, double& std, const core::Rule&) override {
    noise_std = std;
    noise_key = key;
  }
};

// A defence's sample period (a duration key whose value is one of the periods() it
// schedules) of more than half the horizon: it samples at t = 0 and at most once more.
void period_past_half_horizon(const JsonReader& detector, const DefenceValues& values,
                              const detectors::DetectorSpec& defence,
                              const events::SimulationSpec& spec, Warnings& out) {
  const double horizon = events::to_seconds(spec.horizon);
  const std::vector<events::Time> sampled = defence.parameters->periods();
  for (const auto& [key, period] : values.periods) {
    if (2 * period <= spec.horizon ||
        std::find(sampled.begin(), sampled.end(), period) == sampled.end())
      continue;
    const double p = events::to_seconds(period);
    // A default period is named at the key it would have.
    out.push_back({detector.file(), detector.path() + "." + key,
                   std::string(detector.has(key.c_str()) ? "" : "the default ") + seconds(p) +
                       (period >= spec.horizon
                            ? " is not shorter than the horizon (" + seconds(horizon) +
                                  "): the defence samples only at t = 0, once for the whole run"
                            : " is more than half the horizon (" + seconds(horizon) +
                                  "): the defence samples only at t = 0 and t = " + seconds(p)) +
                       milliseconds_meant(p)});
  }
}

// A residual threshold the measurement noise alone exceeds: P(|N(0, s^2)| > eps) is at
// least 0.317 when eps <= s, at every test.
void threshold_within_noise(const JsonReader& detector, const DefenceValues& values,
                            Warnings& out) {
  if (!values.threshold_value || !(values.noise_std > 0)) return;
  const detectors::Threshold& t = *values.threshold_value;
  const bool constant = t.kind == detectors::Threshold::Kind::constant;
  if (!constant && t.kind != detectors::Threshold::Kind::exponential) return;
  const double level = constant ? t.value : t.floor;
  if (level > values.noise_std) return;
  char text[300];
  std::snprintf(text, sizeof text,
                "%g is not above the measurement noise (%s.%s.std = %g): the noise alone "
                "exceeds it at every residual test with probability at least 0.32, so false "
                "alarms are certain",
                level, detector.path().c_str(), values.noise_key.c_str(), values.noise_std);
  // Named at its key also when the threshold is a default.
  out.push_back({detector.file(),
                 detector.path() + "." + values.threshold_key + (constant ? ".value" : ".floor"),
                 text});
}

void defence_warnings(const JsonReader& scenario, const events::SimulationSpec& spec,
                      const detectors::DetectorSpec& detector, Warnings& out) {
  const auto r = scenario.find("detector");
  if (!r) return;
  DefenceValues values;
  detector.parameters->clone()->describe(values);
  period_past_half_horizon(*r, values, detector, spec, out);
  threshold_within_noise(*r, values, out);
}

// An attack that starts at the horizon: it never acts, and the run reports it missed.
void attacks_at_horizon(const JsonReader& scenario, const events::SimulationSpec& spec,
                        Warnings& out) {
  for (std::size_t k = 0; k < spec.attacks.size(); ++k)
    if (spec.attacks[k].start >= spec.horizon)
      warn(out, scenario.at("attacks")[k].at("start"),
           "the attack starts at the horizon (" + seconds(events::to_seconds(spec.horizon)) +
               "), so it never acts; agent " + std::to_string(spec.attacks[k].agent) +
               " still counts as an adversary and is reported as missed");
}

// An attacker no mode links to anyone: its attack reaches no agent.
void attackers_without_links(const JsonReader& scenario, const events::SimulationSpec& spec,
                             Warnings& out) {
  if (spec.topology.kind == events::TopologySpec::Kind::proximity) return;
  std::vector<char> linked(spec.agents(), 0);
  for (const auto& mode : spec.topology.modes)
    for (const auto& e : mode) linked[e.i] = linked[e.j] = 1;
  for (std::size_t k = 0; k < spec.attacks.size(); ++k)
    if (!linked[spec.attacks[k].agent])
      warn(out, scenario.at("attacks")[k].at("agent"),
           "agent " + std::to_string(spec.attacks[k].agent) +
               " has no link in any mode, so its attack reaches no other agent");
}

// Generated modes whose draw is disconnected.
void disconnected_generated_modes(const JsonReader& network, const events::SimulationSpec& spec,
                                  Warnings& out) {
  if (!network.has("modes")) return;
  const JsonReader modes = network.at("modes");
  std::vector<std::size_t> generated, disconnected;
  for (std::size_t k = 0; k < spec.topology.modes.size(); ++k) {
    if (!modes[k].has("generate")) continue;
    generated.push_back(k);
    if (!graph::is_connected({spec.agents(), spec.topology.modes[k]})) disconnected.push_back(k);
  }
  if (disconnected.empty()) return;
  const char* why =
      ": agents in different parts of such a mode cannot reach each other while it holds "
      "(raise the generator's p, radius or degree, or choose another seed)";
  if (generated.size() == 1) {
    warn(out, modes[disconnected[0]].at("generate"),
         std::string("the generated mode is disconnected") + why);
    return;
  }
  std::string list;
  for (std::size_t k : disconnected) list += (list.empty() ? "" : ", ") + std::to_string(k);
  const bool one = disconnected.size() == 1;
  warn(out, one ? modes[disconnected[0]].at("generate") : modes,
       std::to_string(disconnected.size()) + " of " + std::to_string(generated.size()) +
           " generated modes " + (one ? "is" : "are") + " disconnected (mode" + (one ? " " : "s ") +
           list + ")" + why);
}

// DoS that cuts the links for the whole run.
void dos_all_run(const JsonReader& network, const events::SimulationSpec& spec, Warnings& out) {
  const auto dos = network.find("dos");
  if (!dos) return;
  const std::string all = "[0, " + seconds(events::to_seconds(spec.horizon)) + ")";
  if (spec.dos.bernoulli && spec.dos.bernoulli->p >= 1) {
    warn(out, dos->at("bernoulli").at("p"),
         "every slot is down: the links it cuts never carry a message in " + all);
    return;
  }
  const auto& w = spec.dos.windows;  // sorted by start, not overlapping
  if (w.empty() || w.front().start > 0 || w.back().end < spec.horizon) return;
  for (std::size_t k = 1; k < w.size(); ++k)
    if (w[k].start != w[k - 1].end) return;
  if (w.size() == 1)
    warn(out, dos->at("windows")[0],
         "the window covers the whole run " + all + ": the links it cuts never carry a message");
  else
    warn(out, dos->at("windows"),
         "the windows cover the whole run " + all +
             " without a gap: a link that every window "
             "cuts never carries a message");
}

// Packet loss that loses every link in every slot.
void loss_all_run(const JsonReader& network, const events::SimulationSpec& spec, Warnings& out) {
  const auto& p = spec.packet_loss;
  using Kind = events::PacketLossSpec::Kind;
  const bool bernoulli = p.kind == Kind::bernoulli && p.p >= 1;
  const bool chain = p.kind == Kind::gilbert_elliott && p.loss_good >= 1 && p.loss_bad >= 1;
  if (!bernoulli && !chain) return;
  const JsonReader loss = network.at("packet_loss");
  warn(out, bernoulli ? loss.at("p") : loss,
       std::string(bernoulli ? "a loss probability of 1" : "loss_good and loss_bad both 1") +
           ": every link is lost in every slot, so no message ever arrives");
}

}  // namespace

std::vector<core::InputWarning> scenario_warnings(const JsonReader& scenario,
                                                  const events::SimulationSpec& spec,
                                                  const detectors::DetectorSpec& detector) {
  Warnings out;
  const JsonReader network = scenario.at("network");
  dwell_past_horizon(network, spec, out);
  disconnected_generated_modes(network, spec, out);
  dos_all_run(network, spec, out);
  loss_all_run(network, spec, out);
  attacks_at_horizon(scenario, spec, out);
  attackers_without_links(scenario, spec, out);
  defence_warnings(scenario, spec, detector, out);
  return out;
}

}  // namespace rescue::experiments::detail
