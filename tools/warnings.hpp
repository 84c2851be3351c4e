#pragma once
// Warnings about valid but suspicious input (docs/scenario.md, "Warnings"), decided by the
// loaders and shown here, at the edge.
#include <CLI/CLI.hpp>

#include <vector>

#include "core/input_error.hpp"

namespace rescue::tools {

// --warnings-as-errors on `command` (the app, before any subcommand, and every command
// that loads a scenario or campaign, after it): every one sets the same flag.
void add_warnings_as_errors_flag(CLI::App& command);

// One line on stderr per warning, "warning: FILE: WHERE: what and why". With
// --warnings-as-errors and any warning, throws core::InputError (exit 2): call it before
// any work is done or any output opened.
void report_warnings(const std::vector<core::InputWarning>& warnings);

}  // namespace rescue::tools
