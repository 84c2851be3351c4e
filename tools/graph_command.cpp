#include "tools/commands.hpp"

namespace rescue::tools {

void add_graph_commands(CLI::App& app) {
  auto* graph =
      app.add_subcommand("graph", "Graph analysis: metrics, r-robustness, PE connectivity");
  graph->require_subcommand(1);
}

}  // namespace rescue::tools
