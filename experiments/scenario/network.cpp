// The "network" part of a scenario: modes, schedule, DoS, packet loss.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <stdexcept>

#include "core/input_error.hpp"
#include "core/random.hpp"
#include "events/proximity.hpp"
#include "experiments/scenario/parts.hpp"
#include "experiments/scenario/scenario.hpp"
#include "graph/generators.hpp"
#include "graph/io.hpp"

namespace rescue::experiments::detail {

using events::Time;

Time read_time(const JsonReader& r, double horizon, bool allow_horizon) {
  const double s = r.number(0, horizon);
  if (!allow_horizon && s >= horizon)
    r.fail("expected a time before the horizon (" + std::to_string(horizon) + " s)");
  return grid_time(r, s);
}

Time grid_time(const JsonReader& r, double seconds) {
  if (const char* problem = events::off_grid(seconds))
    r.fail(std::string(problem) + ", got " + r.json().dump() + " s");
  return events::from_seconds(seconds);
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

// A mode generated from a seeded graph generator on the scenario's agents. The
// expected number of links is checked against kMaxEdges before generating.
// The pairs of agents within `radius` (<=, as graph::random_geometric links) at their
// initial positions in R^d: sorted along the first axis, each looks only as far as radius.
// None once there are more than `cap` (checked as they are found: a clump of agents
// cannot exhaust memory first).
std::optional<core::EdgeList> geometric_on_agents(const events::SimulationSpec& spec, double radius,
                                                  std::size_t cap) {
  const int n = spec.agents(), d = spec.dimension;
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  auto x = [&](int i, int a) { return spec.position[spec.coordinate(i, a)]; };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return x(a, 0) < x(b, 0); });
  core::EdgeList edges;
  for (int p = 0; p < n; ++p)
    for (int q = p + 1; q < n && x(order[q], 0) - x(order[p], 0) <= radius; ++q) {
      double s = 0;
      for (int a = 0; a < d; ++a) {
        const double dx = x(order[q], a) - x(order[p], a);
        s += dx * dx;
      }
      if (s <= radius * radius) {
        if (edges.size() >= cap) return std::nullopt;
        edges.emplace_back(order[p], order[q]);
      }
    }
  core::normalize(edges);
  return edges;
}

core::EdgeList generate_mode(const JsonReader& g, const events::SimulationSpec& spec,
                             std::uint64_t seed, std::size_t links_before) {
  const int n = spec.agents();
  const std::string kind = g.at("kind").one_of({"erdos_renyi", "random_geometric", "random_regular",
                                                "preferential_attachment", "circulant", "complete",
                                                "complete_bipartite", "path", "cycle", "star"});
  auto only = [&](std::initializer_list<const char*> keys) { g.allow_only(keys); };
  auto count = [&](const char* key, int lo, int hi) {
    return static_cast<int>(g.at(key).integer(lo, hi));
  };
  const double pairs = 0.5 * n * (n - 1.0);
  auto within = [&](double links) {
    if (links > static_cast<double>(kMaxEdges))
      g.fail("would generate about " + std::to_string(static_cast<long long>(links)) +
             " links for " + std::to_string(n) + " agents, more than the limit of " +
             std::to_string(kMaxEdges) + " per mode");
    if (links + static_cast<double>(links_before) > static_cast<double>(kMaxTotalLinks))
      g.fail("would generate about " + std::to_string(static_cast<long long>(links)) +
             " links after " + std::to_string(links_before) +
             " in the modes before it, more than the limit of " + std::to_string(kMaxTotalLinks) +
             " links over all modes");
  };
  if (g.has("seed")) seed = g.at("seed").seed();
  try {
    if (kind == "erdos_renyi") {
      only({"kind", "p", "seed"});
      const double p = g.at("p").number(0, 1);
      within(p * pairs);
      return graph::erdos_renyi(n, p, seed).edges;
    }
    if (kind == "random_geometric") {
      only({"kind", "radius", "seed", "points"});
      const double radius = g.at("radius").number(0, 2);
      // "points": "agents" links the team at its own initial positions (in R^d; with
      // agents.position {"generate": "unit_cube"} the random geometric graph of the
      // team); "own" (the default) draws the generator's points in the unit square.
      if (g.has("points") && g.at("points").one_of({"own", "agents"}) == "agents") {
        if (g.has("seed"))
          g.at("seed").fail("expected no seed with \"points\": \"agents\" (no points are drawn)");
        // The links counted as they are found (the positions are arbitrary: no estimate).
        const std::size_t cap = std::min<std::size_t>(
            kMaxEdges, kMaxTotalLinks - std::min(kMaxTotalLinks, links_before));
        auto edges = geometric_on_agents(spec, radius, cap);
        if (!edges)
          g.fail("links more than " + std::to_string(cap) + " pairs of agents at radius " +
                 std::to_string(radius) + " (the limit of " + std::to_string(kMaxEdges) +
                 " links per mode and " + std::to_string(kMaxTotalLinks) + " over all modes)");
        return *edges;
      }
      within(std::min(1.0, 3.14159265358979 * radius * radius) * pairs);
      return graph::random_geometric(n, radius, seed).edges;
    }
    if (kind == "random_regular") {
      only({"kind", "k", "seed"});
      const int k = count("k", 0, n - 1);
      within(0.5 * n * k);
      return graph::random_regular(n, k, seed).edges;
    }
    if (kind == "preferential_attachment") {
      only({"kind", "r", "seed"});
      const int r = count("r", 1, n);
      within(std::min(pairs, (2.0 * r - 1) * (r - 1) + static_cast<double>(n) * r));
      return graph::preferential_attachment_robust(n, r, seed).edges;
    }
    if (kind == "circulant") {
      only({"kind", "k"});
      const int k = count("k", 1, n);
      within(static_cast<double>(n) * k);
      return graph::circulant(n, k).edges;
    }
    if (kind == "complete_bipartite") {
      only({"kind", "a"});
      const int a = count("a", 0, n);
      within(static_cast<double>(a) * (n - a));
      return graph::complete_bipartite(a, n - a).edges;
    }
    only({"kind"});
    if (kind == "complete") {
      within(pairs);
      return graph::complete(n).edges;
    }
    if (kind == "path") return graph::path(n).edges;
    if (kind == "cycle") return graph::cycle(n).edges;
    return graph::star(n).edges;
  } catch (const std::invalid_argument& e) {
    g.fail("cannot generate this graph for " + std::to_string(n) + " agents: " + e.what());
  }
}

// One mode: {"edges": [...]}, {"file": graph file} or {"generate": {...}}. A generated
// mode without its own seed draws from (scenario seed, mode index).
core::EdgeList read_mode(const JsonReader& r, const events::SimulationSpec& spec,
                         const InputFiles& files, std::uint64_t seed, std::size_t index,
                         std::size_t links_before) {
  const int agents = spec.agents();
  r.expect_object();
  if (r.has("edges") + r.has("file") + r.has("generate") != 1)
    r.fail("expected exactly one of \"edges\", \"file\" or \"generate\"");
  r.allow_only({"edges", "file", "generate"});
  if (r.has("edges")) return read_edge_list(r.at("edges"), agents);
  if (r.has("generate"))
    return generate_mode(
        r.at("generate"), spec,
        core::derive_seed(seed, {static_cast<std::uint64_t>(core::Stream::generator), index}),
        links_before);
  const auto path = files.path(r.at("file"));
  graph::Graph g;
  try {
    const std::string* pinned = files.pinned_bytes(path);
    g = pinned ? graph::parse_graph_file(*pinned, path.string())
               : graph::read_graph_file(path.string());
  } catch (const core::InputError& e) {  // name the scenario's JSON path too
    r.at("file").fail(e.what());
  }
  if (g.nodes != agents)
    r.at("file").fail(path.string() + " has " + std::to_string(g.nodes) + " nodes, the scenario " +
                      std::to_string(agents) + " agents");
  return g.edges;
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
      const Time ns = grid_time(dwell[m], d);
      if (ns <= 0) dwell[m].fail("expected a dwell time of at least 1 ns");
      t.dwell.push_back(ns);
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
    r.allow_only({"kind", "radius", "crossing_tolerance"});
    t.kind = events::TopologySpec::Kind::proximity;
    t.radius = r.at("radius").positive(kMaxMagnitude);
    if (auto tol = r.find("crossing_tolerance")) t.crossing_tolerance = tol->number(1e-15, 1e-3);
  }
}

// A DoS link list may name only links the topology offers (any pair, under proximity).
core::EdgeList read_dos_links(const JsonReader& l, const events::SimulationSpec& spec) {
  core::EdgeList links = read_edge_list(l, spec.agents());
  if (spec.topology.kind == events::TopologySpec::Kind::proximity) return links;
  const core::EdgeList offered = events::union_of_modes(spec.topology);
  for (std::size_t q = 0; q < l.size(0, kMaxEdges); ++q) {
    const core::Edge e = read_edge(l[q], spec.agents());
    if (!std::binary_search(offered.begin(), offered.end(), e))
      l[q].fail("expected a link of some mode of the topology, got [" + std::to_string(e.i) + ", " +
                std::to_string(e.j) +
                "], which no mode has (a DoS window cuts only links "
                "that exist)");
  }
  return links;
}

void read_dos(const JsonReader& r, const events::SimulationSpec& spec, events::DosSpec& dos) {
  r.allow_only({"windows", "bernoulli", "links"});
  const double horizon = events::to_seconds(spec.horizon);
  core::EdgeList links;
  if (auto l = r.find("links")) {
    links = read_dos_links(*l, spec);
    if (links.empty()) l->fail("expected at least one link (omit \"links\" for every link)");
  }
  if (r.has("windows") == r.has("bernoulli"))
    r.fail("expected exactly one of \"windows\" or \"bernoulli\"");
  if (auto b = r.find("bernoulli")) {
    b->allow_only({"trials", "p"});
    const auto trials = b->at("trials").integer(1, 10'000'000);
    // Slot k is [floor(k H / trials), floor((k + 1) H / trials)) in ns: each must hold one.
    if (trials > spec.horizon)
      b->at("trials").fail("expected at most one trial per nanosecond of the horizon (" +
                           std::to_string(spec.horizon) + " ns), got " + std::to_string(trials));
    dos.bernoulli =
        events::DosSpec::Bernoulli{static_cast<int>(trials), b->at("p").number(0, 1), links};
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
      if (auto l = w[k].find("links")) win.links = read_dos_links(*l, spec);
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

void read_network(const JsonReader& r, const InputFiles& files, events::SimulationSpec& spec) {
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
    std::size_t links = 0;
    for (std::size_t k = 0; k < m; ++k) {
      spec.topology.modes.push_back(read_mode(modes[k], spec, files, spec.seed, k, links));
      links += spec.topology.modes.back().size();
      if (links > kMaxTotalLinks)
        modes[k].fail("the modes so far hold " + std::to_string(links) +
                      " links, more than the limit of " + std::to_string(kMaxTotalLinks) +
                      " over all modes");
    }
  }
  read_schedule(schedule, horizon, spec.topology);
  if (proximity) {
    double reach = 0;  // the largest coordinate of a position (formation offsets included)
    for (std::size_t k = 0; k < spec.position.size(); ++k)
      reach = std::max(reach, std::abs(spec.position[k] + spec.formation[k]));
    const double ulp = std::nextafter(reach, INFINITY) - reach;
    const double least = events::kRadiusInUlps * ulp;
    if (spec.topology.radius < least) {
      char msg[200];
      std::snprintf(msg, sizeof msg,
                    "expected a radius of at least %.3g: the positions reach %.3g, where a "
                    "distance is resolved to %.3g (a unit in the last place)",
                    least, reach, ulp);
      schedule.at("radius").fail(msg);
    }
  }
  if (auto d = r.find("dos")) read_dos(*d, spec, spec.dos);
  if (auto p = r.find("packet_loss")) read_packet_loss(*p, horizon, spec.packet_loss);
}

}  // namespace rescue::experiments::detail
