// The "network" part of a scenario: modes, schedule, DoS, packet loss.
#include <algorithm>
#include <map>

#include "experiments/scenario.hpp"
#include "experiments/scenario_parts.hpp"

namespace rescue::experiments::detail {

using events::Time;

Time read_time(const JsonReader& r, double horizon, bool allow_horizon) {
  const double s = r.number(0, horizon);
  if (!allow_horizon && s >= horizon)
    r.fail("expected a time before the horizon (" + std::to_string(horizon) + " s)");
  return events::from_seconds(s);
}

core::Edge read_edge(const JsonReader& r, int agents) {
  r.size(2, 2);
  const int i = static_cast<int>(r[0].integer(0, agents - 1));
  const int j = static_cast<int>(r[1].integer(0, agents - 1));
  if (i == j)
    r.fail("expected a link between two different agents, got a self-loop on " + std::to_string(i));
  return core::Edge(i, j);
}

core::EdgeList read_edge_list(const JsonReader& r, int agents) {
  const std::size_t m = r.size(0, kMaxEdges);
  core::EdgeList edges;
  std::map<core::Edge, std::size_t> seen;
  for (std::size_t k = 0; k < m; ++k) {
    const core::Edge e = read_edge(r[k], agents);
    auto [it, fresh] = seen.emplace(e, k);
    if (!fresh)
      r[k].fail("duplicate link [" + std::to_string(e.i) + ", " + std::to_string(e.j) +
                "] (also at " + r.path() + "[" + std::to_string(it->second) + "])");
    edges.push_back(e);
  }
  core::normalize(edges);
  return edges;
}

namespace {

core::EdgeList read_mode(const JsonReader& r, int agents,
                         const std::filesystem::path& /*base_dir*/) {
  r.allow_only({"edges"});
  return read_edge_list(r.at("edges"), agents);
}

void read_schedule(const JsonReader& r, double horizon, events::TopologySpec& t) {
  const std::string kind = r.at("kind").one_of({"periodic", "explicit", "proximity"});
  const std::size_t modes = t.modes.size();
  if (kind == "periodic") {
    r.allow_only({"kind", "dwell"});
    t.kind = events::TopologySpec::Kind::periodic;
    const JsonReader dwell = r.at("dwell");
    dwell.size(modes, modes);
    for (std::size_t m = 0; m < modes; ++m) {
      const double d = dwell[m].positive(kMaxHorizon);
      if (events::from_seconds(d) <= 0) dwell[m].fail("expected a dwell time of at least 1 ns");
      t.dwell.push_back(events::from_seconds(d));
    }
  } else if (kind == "explicit") {
    r.allow_only({"kind", "switches"});
    t.kind = events::TopologySpec::Kind::switches;
    const JsonReader sw = r.at("switches");
    const std::size_t n = sw.size(1, kMaxEdges);
    for (std::size_t k = 0; k < n; ++k) {
      sw[k].allow_only({"time", "mode"});
      const Time at = read_time(sw[k].at("time"), horizon, false);
      const int mode =
          static_cast<int>(sw[k].at("mode").integer(0, static_cast<std::int64_t>(modes) - 1));
      if (!t.switches.empty() && at <= t.switches.back().first)
        sw[k].at("time").fail("expected switch times in strictly increasing order");
      t.switches.emplace_back(at, mode);
    }
  } else {
    r.allow_only({"kind", "radius"});
    t.kind = events::TopologySpec::Kind::proximity;
    t.radius = r.at("radius").positive(kMaxMagnitude);
  }
}

void read_dos(const JsonReader& r, const events::SimulationSpec& spec, events::DosSpec& dos) {
  r.allow_only({"windows", "bernoulli", "links"});
  const double horizon = events::to_seconds(spec.horizon);
  core::EdgeList links;
  if (auto l = r.find("links")) {
    links = read_edge_list(*l, spec.agents());
    if (links.empty()) l->fail("expected at least one link (omit \"links\" for every link)");
  }
  if (r.has("windows") == r.has("bernoulli"))
    r.fail("expected exactly one of \"windows\" or \"bernoulli\"");
  if (auto b = r.find("bernoulli")) {
    b->allow_only({"trials", "p"});
    dos.bernoulli = events::DosSpec::Bernoulli{
        static_cast<int>(b->at("trials").integer(1, 10'000'000)), b->at("p").number(0, 1), links};
    return;
  }
  const JsonReader w = r.at("windows");
  const std::size_t n = w.size(0, kMaxEdges);
  std::vector<std::pair<events::DosWindow, std::size_t>> windows;
  for (std::size_t k = 0; k < n; ++k) {
    events::DosWindow win;
    win.links = links;
    if (w[k].json().is_object()) {
      w[k].allow_only({"start", "end", "links"});
      win.start = read_time(w[k].at("start"), horizon);
      win.end = read_time(w[k].at("end"), horizon);
      if (auto l = w[k].find("links")) win.links = read_edge_list(*l, spec.agents());
    } else {
      w[k].size(2, 2);
      win.start = read_time(w[k][0], horizon);
      win.end = read_time(w[k][1], horizon);
    }
    if (win.end <= win.start) w[k].fail("expected a window [start, end) with start < end");
    windows.emplace_back(std::move(win), k);
  }
  std::stable_sort(windows.begin(), windows.end(),
                   [](const auto& a, const auto& b) { return a.first.start < b.first.start; });
  for (std::size_t k = 1; k < windows.size(); ++k)
    if (windows[k].first.start < windows[k - 1].first.end)
      w[windows[k].second].fail("window overlaps " + w.path() + "[" +
                                std::to_string(windows[k - 1].second) +
                                "] (windows may touch but not overlap)");
  for (auto& [win, k] : windows) dos.windows.push_back(std::move(win));
}

void read_packet_loss(const JsonReader& r, double horizon, events::PacketLossSpec& p) {
  const std::string kind = r.at("kind").one_of({"none", "bernoulli", "gilbert_elliott"});
  if (kind == "none") {
    r.allow_only({"kind"});
    return;
  }
  if (kind == "bernoulli") {
    r.allow_only({"kind", "p", "slot"});
    p.kind = events::PacketLossSpec::Kind::bernoulli;
    p.p = r.at("p").number(0, 1);
  } else {
    r.allow_only({"kind", "p_good_bad", "p_bad_good", "loss_bad", "loss_good", "slot"});
    p.kind = events::PacketLossSpec::Kind::gilbert_elliott;
    p.p_good_bad = r.at("p_good_bad").number(0, 1);
    p.p_bad_good = r.at("p_bad_good").number(0, 1);
    p.loss_bad = r.at("loss_bad").number(0, 1);
    if (auto g = r.find("loss_good")) p.loss_good = g->number(0, 1);
  }
  p.slot = read_time(r.at("slot"), horizon);
  if (p.slot <= 0) r.at("slot").fail("expected a slot of at least 1 ns");
}

}  // namespace

void read_network(const JsonReader& r, const std::filesystem::path& base_dir,
                  events::SimulationSpec& spec) {
  r.allow_only({"modes", "schedule", "dos", "packet_loss"});
  const double horizon = events::to_seconds(spec.horizon);
  const JsonReader schedule = r.at("schedule");
  const bool proximity = schedule.has("kind") && schedule.at("kind").json() == "proximity";
  if (proximity) {
    if (r.has("modes"))
      r.at("modes").fail("not allowed with a proximity schedule (links come from the radius)");
  } else {
    const JsonReader modes = r.at("modes");
    const std::size_t m = modes.size(1, 100'000);
    for (std::size_t k = 0; k < m; ++k)
      spec.topology.modes.push_back(read_mode(modes[k], spec.agents(), base_dir));
  }
  read_schedule(schedule, horizon, spec.topology);
  if (auto d = r.find("dos")) read_dos(*d, spec, spec.dos);
  if (auto p = r.find("packet_loss")) read_packet_loss(*p, horizon, spec.packet_loss);
}

}  // namespace rescue::experiments::detail
