// rescue: command-line front end of rescue-sim. Thin: parse, call, print.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <iostream>

#include "core/input_error.hpp"
#include "core/output_file.hpp"
#include "experiments/run/run.hpp"
#include "tools/commands.hpp"
#include "tools/option_values.hpp"
#include "tools/unknown_subcommand.hpp"
#include "tools/warnings.hpp"

int main(int argc, char** argv) {
  rescue::core::remove_temporaries_on_signal();  // no .tmp.PID left behind by Ctrl-C or kill
  CLI::App app{
      "rescue-sim: exact event-driven simulation of resilient multi-robot consensus\n"
      "(Bahrami & Jafarnejadsani, RESCUE) with DoS, packet loss and adversaries."};
  app.require_subcommand(1);
  std::string level = "warn";
  app.add_option("--log-level", level,
                 "Log verbosity on stderr: trace, debug, info, warn, error, off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}))
      ->capture_default_str();
  rescue::tools::add_warnings_as_errors_flag(app);
  app.set_version_flag("--version", std::string("rescue-sim ") + rescue::experiments::version());
  app.parse_complete_callback([&] {
    auto logger = spdlog::stderr_color_st("rescue");
    spdlog::set_default_logger(logger);
    spdlog::set_level(spdlog::level::from_str(level));
  });
  rescue::tools::add_run_command(app);
  rescue::tools::add_graph_commands(app);
  rescue::tools::add_scenario_commands(app);
  rescue::tools::add_campaign_commands(app);
  rescue::tools::add_check_command(app);
  rescue::tools::add_reach_command(app);
  rescue::tools::add_reference_command(app);
  try {
    rescue::tools::read_values_strictly(app);  // every option declared above
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {  // a status passed on (plot script, MPI peer)
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    if (const auto unknown = rescue::tools::unknown_subcommand(app)) {
      std::fprintf(stderr, "rescue: command line: %s\n", unknown->c_str());
      return 2;
    }
    // One line like every other bad input (CLI11 would add a second, "Run with --help").
    std::fprintf(stderr, "rescue: command line: %s (see --help)\n", e.what());
    return 2;
  } catch (const rescue::core::InputError& e) {
    std::fprintf(stderr, "rescue: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rescue: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
