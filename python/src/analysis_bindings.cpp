// Graphs, PE analysis and the theorem checks: rescue.graph, rescue.pe, rescue.check.
#include <pybind11/stl.h>

#include <optional>
#include <stdexcept>

#include "core/input_error.hpp"
#include "experiments/checks/checks.hpp"
#include "experiments/reach/paper_for_all.hpp"
#include "experiments/reach/reach_json.hpp"
#include "experiments/run/graph_json.hpp"
#include "experiments/run/pe_report.hpp"
#include "graph/generator_catalogue.hpp"
#include "graph/io.hpp"
#include "graph/metrics.hpp"
#include "python/src/bindings.hpp"

namespace rescue::python {
namespace {

using ScenarioPtr = std::shared_ptr<experiments::Scenario>;
using Pairs = std::vector<std::pair<int, int>>;
// Python's ints, as wide as a node count or an id from Python may be before it is checked.
using WidePairs = std::vector<std::pair<std::int64_t, std::int64_t>>;

std::pair<int, Pairs> plain(const graph::Graph& g) {
  Pairs edges;
  edges.reserve(g.edges.size());
  for (const auto& e : g.edges) edges.emplace_back(e.i, e.j);
  return {g.nodes, edges};
}

// A graph handed over from Python, under the rules and limits of a graph file
// (graph/io_rules.hpp): the edges' ids first (an id past the node limit is the edge's
// fault even when the node count was inferred from it), then the count, named "nodes".
graph::Graph graph_of(std::int64_t nodes, const WidePairs& edges, const char* source) {
  try {
    graph::EdgeCollector collected(
        source, [](std::size_t k) { return "edges[" + std::to_string(k) + "]"; });
    for (const auto& [i, j] : edges) collected.add(i, j);
    graph::check_node_count(nodes, source, "nodes");
    collected.set_nodes(nodes);
    return collected.finish();
  } catch (const core::InputError& e) {  // the edges are the argument "graph"
    if (e.where() == "nodes") throw;
    throw core::InputError(source, "graph", e.where() + ": " + e.expected());
  }
}

std::string metrics(std::int64_t nodes, const WidePairs& edges, double time_limit) {
  if (!(time_limit >= 0))
    throw core::InputError("rescue.graph.metrics", "time_limit",
                           "expected seconds >= 0 (0: no limit)");
  const graph::Graph g = graph_of(nodes, edges, "rescue.graph.metrics");
  return without_gil([&](SignalPoll&) {
    graph::MetricsOptions options;
    options.time_limit = time_limit;
    return experiments::metrics_to_json(graph::graph_metrics(g, options)).dump();
  });
}

std::pair<int, Pairs> generate(const std::string& kind, const graph::GeneratorParameters& p) {
  const graph::GeneratorKind* k = graph::find_generator(kind);
  if (!k) {
    std::string names;
    for (const auto& g : graph::generator_kinds()) names += (names.empty() ? "" : ", ") + g.name;
    throw core::InputError("rescue.graph.generate", "kind",
                           "expected one of " + names + ", got \"" + kind + "\"");
  }
  try {
    return plain(k->make(p));
  } catch (const std::invalid_argument& e) {
    throw core::InputError("rescue.graph.generate", kind, e.what());
  }
}

std::string pe(const ScenarioPtr& sc, const experiments::PeRequest& request) {
  return without_gil([&](SignalPoll&) {
    return experiments::pe_report(*sc, request, {"rescue.pe", /*keywords=*/true}).json.dump();
  });
}

std::string check(const ScenarioPtr& sc, const experiments::CheckOptions& options) {
  return without_gil([&](SignalPoll&) {
    return experiments::checks_to_json(experiments::run_checks(*sc, options)).dump();
  });
}

// rescue.reach: the JSON of `rescue reach --json` for a ball of `radius`, a box of
// half-widths (JSON text in the agents form), or else the scenario's initial_set.
std::string reach(const ScenarioPtr& sc, std::optional<double> radius,
                  std::optional<std::string> box, bool positions_only,
                  std::optional<double> sample_dt, int threads, const std::string& propagation) {
  const char* source = "rescue.reach";
  namespace rx = experiments::reach;
  rx::ReachOptions o;
  if (!radius && !box && sc->initial_set) {
    if (positions_only)
      throw core::InputError(
          source, "positions_only",
          "ball or box with it (the scenario's initial_set says positions_only)");
    o.set = *sc->initial_set;
  } else if (radius.has_value() == box.has_value()) {
    throw core::InputError(source, "ball",
                           radius ? "one of ball (a radius) and box (half-widths), not both"
                                  : "ball (a radius) or box (half-widths): the scenario has no "
                                    "initial_set");
  } else if (radius) {
    if (!(*radius > 0) || !std::isfinite(*radius))
      throw core::InputError(source, "ball", "a radius > 0");
    o.set.radius = *radius;
    o.set.positions_only = positions_only;
  } else {
    o.set = rx::read_box(nlohmann::json::parse(*box), "rescue.reach(box=...)",
                         sc->simulation->agents(), sc->simulation->dimension, positions_only);
  }
  if (sample_dt) {
    if (!(*sample_dt > 0) || !std::isfinite(*sample_dt) || events::from_seconds(*sample_dt) < 1)
      throw core::InputError(source, "sample_dt", "seconds >= 1e-9");
    o.sample_dt = events::from_seconds(*sample_dt);
  }
  if (threads < 1 || threads > 256) throw core::InputError(source, "threads", "1 to 256");
  const auto method = core::propagation_method(propagation);
  if (!method) throw core::InputError(source, "propagation", "one of auto, dense, cascade, sparse");
  o.propagation = *method;
  o.execution.threads = threads;
  return without_gil([&](SignalPoll&) {
    const auto result = rx::reach(experiments::resolve(*sc), o);
    auto out = rx::reach_json(result, *sc->simulation, o.set);
    out["paper"] = rx::paper_json(rx::paper_checks(*sc));
    return out.dump();
  });
}

}  // namespace

void bind_analysis(py::module_& m) {
  m.def("reach", &reach, py::arg("scenario"), py::arg("ball"), py::arg("box"),
        py::arg("positions_only"), py::arg("sample_dt"), py::arg("threads"),
        py::arg("propagation"));
  m.def("graph_metrics", &metrics, py::arg("nodes"), py::arg("edges"), py::arg("time_limit"));
  m.def(
      "read_graph_file",
      [](const std::string& path) { return plain(graph::read_graph_file(path)); }, py::arg("path"));
  m.def(
      "generator_kinds",
      [] {
        py::list out;
        for (const auto& k : graph::generator_kinds())
          out.append(py::make_tuple(k.name, k.help, k.seeded, k.params));
        return out;
      },
      "(name, help, seeded, parameters) of every generator");
  m.def(
      "generate",
      [](const std::string& kind, int nodes, double p, double radius, int degree, int k, int a,
         int b, int r, std::uint64_t seed) {
        graph::GeneratorParameters q;
        q.nodes = nodes, q.p = p, q.radius = radius, q.degree = degree, q.k = k, q.a = a, q.b = b,
        q.r = r, q.seed = seed;
        return generate(kind, q);
      },
      py::arg("kind"), py::arg("nodes"), py::arg("p"), py::arg("radius"), py::arg("degree"),
      py::arg("k"), py::arg("a"), py::arg("b"), py::arg("r"), py::arg("seed"));
  m.def(
      "pe",
      [](const ScenarioPtr& sc, double window, double delta, int grid, double time_limit,
         bool isolations, std::optional<std::vector<int>> adversaries) {
        experiments::PeRequest q;
        q.window = window, q.delta = delta, q.grid = grid, q.time_limit = time_limit;
        q.isolations = isolations, q.adversaries = std::move(adversaries);
        return pe(sc, q);
      },
      py::arg("scenario"), py::arg("window"), py::arg("delta"), py::arg("grid"),
      py::arg("time_limit"), py::arg("isolations"), py::arg("adversaries"));
  m.def(
      "check",
      [](const ScenarioPtr& sc, std::optional<double> window, double delta, std::optional<int> F,
         double time_limit, std::optional<double> beta, std::optional<double> lambda_x,
         bool dynamics, bool for_all, std::optional<double> for_all_radius) {
        experiments::CheckOptions o;
        o.window = window, o.delta = delta, o.F = F, o.time_limit = time_limit, o.beta = beta;
        o.lambda_x = lambda_x, o.dynamics = dynamics, o.names = {"rescue.check", /*keywords=*/true};
        o.for_all = for_all, o.for_all_radius = for_all_radius;
        return check(sc, o);
      },
      py::arg("scenario"), py::arg("window"), py::arg("delta"), py::arg("F"), py::arg("time_limit"),
      py::arg("beta"), py::arg("lambda_x"), py::arg("dynamics"), py::arg("for_all"),
      py::arg("for_all_radius"));
}

}  // namespace rescue::python
