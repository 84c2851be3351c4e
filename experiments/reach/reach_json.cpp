#include "experiments/reach/reach_json.hpp"

#include <algorithm>
#include <cstdio>

#include "experiments/scenario/agents_form.hpp"

namespace rescue::experiments::reach {

namespace {

nlohmann::ordered_json maximum_json(const events::SimulationSpec& spec, const Maximum& m) {
  return {{"max", m.value},
          {"time", events::to_seconds(m.time)},
          {"worst_x0", initial_state_json(spec, m.x0)}};
}

void row(std::ostream& out, std::initializer_list<double> values) {
  char buf[32];
  bool first = true;
  for (double v : values) {
    std::snprintf(buf, sizeof buf, "%.17g", v);
    out << (first ? "" : ",") << buf;
    first = false;
  }
  out << '\n';
}

}  // namespace

nlohmann::ordered_json initial_state_json(const events::SimulationSpec& spec,
                                          const InitialState& x) {
  return experiments::initial_state_json(spec, x.position, x.velocity);
}

nlohmann::ordered_json reach_json(const ReachResult& r, const events::SimulationSpec& spec,
                                  const InitialSet& set) {
  nlohmann::ordered_json out;
  nlohmann::ordered_json s;
  if (set.kind == InitialSet::Kind::ball) {
    s = {{"kind", "ball"}, {"radius", set.radius}};
  } else {
    nlohmann::ordered_json widths = {{"position", agents_form(spec, set.position_half_width)}};
    if (!set.positions_only) widths["velocity"] = agents_form(spec, set.velocity_half_width);
    s = {{"kind", "box"}, {"half_widths", std::move(widths)}};
  }
  s["positions_only"] = set.positions_only;
  out["set"] = std::move(s);
  out["columns"] = r.columns;
  out["end"] = events::to_seconds(r.end);
  out["fingerprint"] = r.fingerprint;
  if (r.certified()) {
    out["decisions"] = "certified";
  } else if (r.undecided_link) {
    const UndecidedLink& u = *r.undecided_link;
    out["decisions"] = {
        {"undecided",
         {{"time", events::to_seconds(u.time)},
          {"decision", "link"},
          {"pair", {u.i, u.j}},
          {"radius", u.radius},
          {"min", u.min},
          {"max", u.max},
          {"witnesses",
           {initial_state_json(spec, u.linked), initial_state_json(spec, u.unlinked)}}}}};
  } else {
    const Undecided& u = *r.undecided;
    out["decisions"] = {
        {"undecided",
         {{"time", events::to_seconds(u.time)},
          {"decision", "residual_test"},
          {"detector", u.detector},
          {"neighbour", u.neighbour},
          {"threshold", u.threshold},
          {"min", u.min},
          {"max", u.max},
          {"witnesses", {initial_state_json(spec, u.flags), initial_state_json(spec, u.passes)}}}}};
  }
  out["tests"] = r.tests;
  out["flagged_for_all"] = r.flagged;
  // Per adversary, the first test at which every x(0) of the set detects it.
  nlohmann::ordered_json detections = nlohmann::ordered_json::array();
  std::vector<int> adversaries;
  for (const auto& a : spec.attacks) adversaries.push_back(a.agent);
  std::sort(adversaries.begin(), adversaries.end());
  adversaries.erase(std::unique(adversaries.begin(), adversaries.end()), adversaries.end());
  for (int agent : adversaries) {
    nlohmann::ordered_json d = {{"adversary", agent}, {"first_guaranteed", nullptr}};
    for (const auto& g : r.detections)
      if (g.neighbour == agent) {
        d["first_guaranteed"] = events::to_seconds(g.time);
        d["detector"] = g.detector;
        break;
      }
    detections.push_back(std::move(d));
  }
  out["detections"] = std::move(detections);
  nlohmann::ordered_json pairs = nlohmann::ordered_json::array();
  for (const auto& p : r.pairs) {
    nlohmann::ordered_json j = {{"detector", p.detector}, {"neighbour", p.neighbour}};
    j.update(maximum_json(spec, p.max));
    pairs.push_back(std::move(j));
  }
  out["pairs"] = std::move(pairs);
  out["disagreement"] = maximum_json(spec, r.disagreement);
  out["speed"] = maximum_json(spec, r.speed);
  return out;
}

void write_test_envelopes(std::ostream& out, const ReachResult& r) {
  out << "t,detector,neighbour,residual,min,max,threshold\n";
  for (const auto& e : r.test_envelopes)
    row(out, {events::to_seconds(e.time), double(e.detector), double(e.neighbour), e.nominal, e.min,
              e.max, e.threshold});
}

void write_team_envelopes(std::ostream& out, const ReachResult& r) {
  out << "t,spread,spread_max,speed,speed_max\n";
  for (const auto& e : r.team)
    row(out, {events::to_seconds(e.time), e.spread, e.spread_max, e.speed, e.speed_max});
}

}  // namespace rescue::experiments::reach
