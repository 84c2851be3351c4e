#pragma once
// Each subcommand family registers itself on the `rescue` app. Handlers parse,
// call a library, print; they throw core::InputError for bad input (exit 2).
#include <CLI/CLI.hpp>

namespace rescue::tools {

// For options naming an output: an empty name is refused, not taken for "no output".
inline const CLI::Validator kOutputName(
    [](const std::string& s) {
      return s.empty() ? std::string("expected a file name, got \"\"") : "";
    },
    "PATH", "output name");

void add_run_command(CLI::App& app);
void add_graph_commands(CLI::App& app);
void add_pe_command(CLI::App& graph);
void add_scenario_commands(CLI::App& app);
void add_campaign_commands(CLI::App& app);
void add_check_command(CLI::App& app);
void add_reach_command(CLI::App& app);
void add_reference_command(CLI::App& app);

}  // namespace rescue::tools
