#include "experiments/reach/reach_json.hpp"

#include <cstdio>

namespace rescue::experiments::reach {

namespace {

nlohmann::ordered_json agents_form(const events::SimulationSpec& spec,
                                   const std::vector<double>& values) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (int i = 0; i < spec.agents(); ++i) {
    if (spec.dimension == 1) {
      out.push_back(values[i]);
      continue;
    }
    nlohmann::ordered_json axes = nlohmann::ordered_json::array();
    for (int a = 0; a < spec.dimension; ++a) axes.push_back(values[spec.coordinate(i, a)]);
    out.push_back(std::move(axes));
  }
  return out;
}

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
  return {{"position", agents_form(spec, x.position)}, {"velocity", agents_form(spec, x.velocity)}};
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
  if (!r.undecided) {
    out["decisions"] = "certified";
  } else {
    const Undecided& u = *r.undecided;
    out["decisions"] = {
        {"undecided",
         {{"time", events::to_seconds(u.time)},
          {"detector", u.detector},
          {"neighbour", u.neighbour},
          {"threshold", u.threshold},
          {"min", u.min},
          {"max", u.max},
          {"witnesses", {initial_state_json(spec, u.flags), initial_state_json(spec, u.passes)}}}}};
  }
  out["tests"] = r.tests;
  out["flagged_for_all"] = r.flagged;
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
