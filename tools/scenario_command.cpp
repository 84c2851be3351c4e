// `rescue scenario generate`: write a reproducible large switching scenario.
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "core/input_error.hpp"
#include "core/output_file.hpp"
#include "experiments/scenario/scale_scenario.hpp"
#include "experiments/scenario/scenario.hpp"
#include "tools/commands.hpp"
#include "tools/warnings.hpp"

namespace rescue::tools {

void add_scenario_commands(CLI::App& app) {
  auto* scenario =
      app.add_subcommand("scenario", "Scenario files: generate large reproducible scenarios");
  scenario->require_subcommand(1);
  auto o = std::make_shared<experiments::ScaleOptions>();
  auto out = std::make_shared<std::string>();
  auto* gen = scenario->add_subcommand(
      "generate",
      "Write a connected sparse switching scenario: N agents on M modes (random geometric graphs "
      "on the\n"
      "unit torus with about D mean degree at every N, each connected; or r-robust preferential "
      "attachment), periodic "
      "switching and\n"
      "Bernoulli DoS sized for about --events network events, F replace-mode ramp attackers on "
      "random agents,\n"
      "the 2-hop detector at --sample-period. Same options and seed, same file.");
  gen->add_option("--agents", o->agents, "Number of agents N")->capture_default_str();
  gen->add_option("--degree", o->degree, "Mean degree of each mode")->capture_default_str();
  gen->add_option("--modes", o->modes, "Number of switching modes M")->capture_default_str();
  gen->add_option("--dos-p", o->dos_p, "Probability that a DoS slot is down")
      ->capture_default_str();
  gen->add_option("--adversaries", o->adversaries, "Number of attackers F")->capture_default_str();
  gen->add_option("--seed", o->seed, "Seed of every random choice")->capture_default_str();
  gen->add_option("--horizon", o->horizon, "Horizon in seconds")->capture_default_str();
  gen->add_option("--sample-period", o->sample_period, "Detector sample period in seconds")
      ->capture_default_str();
  gen->add_option("--events", o->network_events,
                  "About how many network events (switches + DoS ends)")
      ->capture_default_str();
  gen->add_option("--dimension", o->dimension,
                  "Agents in R^d, d = 1, 2 or 3: the same graphs, events and attackers at "
                  "every d (positions in [0, 10]^d, each attacker's ramp along a random "
                  "direction)")
      ->capture_default_str();
  gen->add_option("--kind", o->kind, "Mode graphs: geometric or attachment")
      ->check(CLI::IsMember({"geometric", "attachment"}))
      ->capture_default_str();
  gen->add_option("-o,--output", *out, "Scenario file to write")->required()->check(kOutputName);
  add_warnings_as_errors_flag(*gen);
  gen->callback([o, out] {
    core::OutputFile file(*out, "--output");  // checked before the generation
    nlohmann::ordered_json sc;
    try {
      sc = experiments::scale_scenario(*o);
    } catch (const std::invalid_argument& e) {  // from a graph generator
      throw core::InputError(core::kCommandLine, "rescue scenario generate", e.what());
    }
    const std::string text = sc.dump(1) + "\n";
    // What we write, `rescue run` loads: the same loader, before the file exists.
    std::vector<core::InputWarning> warnings;
    try {
      warnings =
          experiments::scenario_from_text(text, *out, std::filesystem::path(*out).parent_path())
              .warnings;
    } catch (const core::InputError& e) {
      throw core::InputError(core::kCommandLine, experiments::scale_option_at(*o, e.where()),
                             "the scenario these options make would not load (" + e.where() + ": " +
                                 e.expected() + ")");
    }
    report_warnings(warnings);
    file.stream() << text;
    file.commit();
  });
}

}  // namespace rescue::tools
