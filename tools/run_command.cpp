#include "tools/commands.hpp"

namespace rescue::tools {

void add_run_command(CLI::App& app) { app.add_subcommand("run", "Run one scenario"); }

}  // namespace rescue::tools
