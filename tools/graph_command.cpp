// `rescue graph ...`: parse, call graph/, print.
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/input_error.hpp"
#include "core/output_file.hpp"
#include "experiments/run/graph_json.hpp"
#include "graph/generator_catalogue.hpp"
#include "graph/io.hpp"
#include "graph/metrics.hpp"
#include "tools/commands.hpp"

namespace rescue::tools {

namespace {

void print_table(const std::string& file, const graph::Metrics& m) {
  const auto& r = m.robustness;
  std::printf("graph                %s\n", file.c_str());
  std::printf("nodes                %d\n", m.nodes);
  std::printf("edges                %lld\n", m.edges);
  if (m.lambda2)
    std::printf("lambda2              %.12g\n", *m.lambda2);
  else
    std::printf("lambda2              (not computed: more than %d nodes)\n",
                graph::kMaxDenseSpectralNodes);
  std::printf("vertex connectivity  %d\n", m.vertex_connectivity);
  std::printf("edge connectivity    %d\n", m.edge_connectivity);
  std::printf("min degree           %d\n", m.min_degree);
  std::printf("connected            %s\n", m.connected ? "yes" : "no");
  if (r.exact)
    std::printf("r-robustness         %d (exact)\n", *r.value);
  else
    std::printf("r-robustness         between %d and %d (time limit reached)\n", r.lower, r.upper);
  if (!r.witness.S1.empty()) {
    auto list = [](const std::vector<int>& s) {  // the first 30; --json has them all
      std::string out;
      for (std::size_t k = 0; k < s.size() && k < 30; ++k)
        out += (k ? " " : "") + std::to_string(s[k]);
      if (s.size() > 30) out += " ... (" + std::to_string(s.size()) + " vertices)";
      return out;
    };
    std::printf("witness S1           {%s}\n", list(r.witness.S1).c_str());
    std::printf("witness S2           {%s}\n", list(r.witness.S2).c_str());
  }
}

void add_metrics(CLI::App& graph) {
  auto* cmd = graph.add_subcommand("metrics",
                                   "Connectivity metrics and exact r-robustness of a graph file");
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto limit = std::make_shared<double>(60.0);
  cmd->add_option("GRAPH_FILE", *file, "Graph file: .json, .graphml, .dot/.gv or .npy")->required();
  cmd->add_flag("--json", *json, "Print one JSON object instead of a table");
  cmd->add_option("--time-limit", *limit,
                  "Seconds allowed for exact r-robustness; past it r is reported as certified "
                  "lower/upper bounds with exact=false. 0 = no limit")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->callback([=] {
    const graph::Graph g = graph::read_graph_file(*file);
    graph::MetricsOptions options;
    options.time_limit = *limit;
    const graph::Metrics m = graph::graph_metrics(g, options);
    if (*json)
      std::cout << experiments::metrics_to_json(m).dump() << "\n";
    else
      print_table(*file, m);
  });
}

// The bytes of g in the format of `path`'s extension, refused (InputError naming
// --output) unless `graph metrics` would read them back: read_graph_file's size limit
// (for .npy decided before the N^2 bytes exist) and its parser, before the file exists.
std::string readable_graph_file(const std::string& path, const graph::Graph& g) {
  const auto refuse = [](const std::string& expected) {
    throw core::InputError(core::kCommandLine, "--output", expected);
  };
  const std::string limit = std::to_string(graph::kMaxGraphFileBytes);
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".npy" && static_cast<double>(g.nodes) * g.nodes > graph::kMaxGraphFileBytes)
    refuse("a .npy adjacency of " + std::to_string(g.nodes) +
           " nodes is nodes^2 bytes, more than the " + limit + " a graph file may have; use .json");
  const std::string bytes = graph::format_graph_file(path, g);
  if (bytes.size() > graph::kMaxGraphFileBytes)
    refuse("the file would be " + std::to_string(bytes.size()) + " bytes, more than the " + limit +
           " a graph file may have");
  try {
    if (ext == ".json")
      graph::parse_graph_json(bytes, path);
    else if (ext == ".npy")
      graph::parse_graph_npy(bytes, path);
    else if (ext == ".graphml")
      graph::parse_graphml(bytes, path);
    else
      graph::parse_dot(bytes, path);
  } catch (const core::InputError& e) {
    refuse(std::string("the generated graph would not read back (") + e.what() + ")");
  }
  return bytes;
}

void add_generate(CLI::App& graph) {
  auto* gen = graph.add_subcommand(
      "generate", "Write a generated graph; the output format follows the extension of -o");
  gen->require_subcommand(1);
  for (const graph::GeneratorKind& kind : graph::generator_kinds()) {
    auto* cmd = gen->add_subcommand(kind.name, kind.help);
    auto p = std::make_shared<graph::GeneratorParameters>();
    auto out = std::make_shared<std::string>();
    for (const auto& param : kind.params) {
      if (param == "nodes")
        cmd->add_option("-n,--nodes", p->nodes, "Number of vertices")->required();
      if (param == "p") cmd->add_option("-p,--p", p->p, "Edge probability in [0, 1]")->required();
      if (param == "radius")
        cmd->add_option("--radius", p->radius, "Connection radius in the unit square")->required();
      if (param == "degree")
        cmd->add_option("-k,--degree", p->degree, "Degree of every vertex")->required();
      if (param == "k") cmd->add_option("-k", p->k, "Offsets 1..k (need 2k < n)")->required();
      if (param == "a") cmd->add_option("-a", p->a, "Size of the first part")->required();
      if (param == "b") cmd->add_option("-b", p->b, "Size of the second part")->required();
      if (param == "r")
        cmd->add_option("-r", p->r, "Robustness to guarantee (links per new node)")->required();
    }
    cmd->add_option("--seed", p->seed,
                    kind.seeded ? "Seed: the same (parameters, seed) give the same graph everywhere"
                                : "Ignored: this family is deterministic")
        ->capture_default_str();
    cmd->add_option("-o,--output", *out,
                    "Output file (.json, .graphml, .dot, .gv, .npy), written atomically")
        ->required()
        ->check(kOutputName);
    cmd->callback([p, out, &kind] {
      core::OutputFile file(*out, "--output");  // checked before the generation
      graph::require_graph_extension(*out, "--output");
      graph::Graph g;
      try {
        g = kind.make(*p);
      } catch (const std::invalid_argument& e) {
        throw core::InputError(core::kCommandLine, "graph generate " + kind.name, e.what());
      }
      file.stream() << readable_graph_file(*out, g);
      file.commit();
      std::printf("wrote %s: %d nodes, %zu edges\n", out->c_str(), g.nodes, g.edges.size());
    });
  }
}

}  // namespace

void add_graph_commands(CLI::App& app) {
  auto* graph =
      app.add_subcommand("graph", "Graph analysis: metrics, r-robustness, PE connectivity");
  graph->require_subcommand(1);
  add_metrics(*graph);
  add_generate(*graph);
  add_pe_command(*graph);
}

}  // namespace rescue::tools
