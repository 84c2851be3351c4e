// `rescue reach SCENARIO --ball R`: the run for every initial state of a set at once
// (experiments/reach/reach.hpp, docs/reach.md). Parse, call experiments, print.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "core/input_error.hpp"
#include "core/output_file.hpp"
#include "experiments/reach/paper_for_all.hpp"
#include "experiments/reach/reach_json.hpp"
#include "tools/commands.hpp"
#include "tools/warnings.hpp"

namespace rescue::tools {
namespace {

struct ReachArgs {
  std::string scenario, box, tests, team, propagation = "auto";
  double ball = 0, sample_dt = 0;
  bool positions_only = false, json = false, no_paper = false;
  int threads = 1;
};

const char* kReachHelp =
    "For a fixed sequence of events every state, residual and distance of the run is affine\n"
    "in x(0), so one run that carries the columns of the state-transition map (2N of them,\n"
    "N with --positions-only; the same for every axis) gives the run of every x(0) in the\n"
    "set. Each residual test is decided for the whole set (all flag, none flags); while\n"
    "every test is, the events are those of every x(0) in the set and the envelopes are\n"
    "exact. At the first test that some x(0) pass and others fail, the run stops and\n"
    "reports two witnesses, each reproduced by `rescue run` with it as the scenario's agents.\n"
    "Output (--json): decisions (\"certified\" or {\"undecided\": ...}), pairs (the largest\n"
    "residual of every tested (detector, neighbour) over the set and the run, with the\n"
    "worst x(0)), disagreement (max ||p~_i - p~_j|| over cooperative agents) and speed\n"
    "(max ||v_i||), each with its time and worst x(0); paper: prop:convergence_PE_like and\n"
    "thm:detectability_local for every x(0) (as rescue check --for-all): holds_for_all, a\n"
    "counterexample, and the ratio paper bound / exact maximum (min, median, max).\n"
    "The set: --ball R, --box FILE, or the scenario's own key initial_set ({\"ball\": R} or\n"
    "{\"box\": {...}}, with \"positions_only\"), which campaigns use too; a flag replaces it.\n"
    "docs/reach.md has the method.\n"
    "A proximity network's links are decided for the set too (the distance's range over it\n"
    "against the radius, at every instant). Not certified yet (refused, exit 2): sampled or\n"
    "external control laws, the theorem threshold (it scales with ||x(0)||).";

experiments::reach::InitialSet initial_set(const ReachArgs& a, const CLI::App& cmd,
                                           const experiments::Scenario& sc) {
  const bool ball = cmd.count("--ball") > 0, box = !a.box.empty();
  if (!ball && !box && sc.initial_set) {  // the scenario's own set
    if (a.positions_only)
      throw core::InputError(core::kCommandLine, "--positions-only",
                             "--ball R or --box FILE with it (the scenario's initial_set says "
                             "positions_only itself)");
    return *sc.initial_set;
  }
  if (ball == box)
    throw core::InputError(core::kCommandLine, ball ? "--box" : "--ball",
                           ball ? "one of --ball R and --box FILE, not both"
                                : "--ball R or --box FILE (the scenario has no initial_set)");
  if (box)
    return experiments::reach::read_box(a.box, sc.simulation->agents(), sc.simulation->dimension,
                                        a.positions_only);
  if (!(a.ball > 0) || !std::isfinite(a.ball))
    throw core::InputError(core::kCommandLine, "--ball", "a radius > 0");
  experiments::reach::InitialSet set;
  set.radius = a.ball;
  set.positions_only = a.positions_only;
  return set;
}

void print_text(const experiments::reach::ReachResult& r) {
  if (r.certified()) {
    std::printf("decisions certified for the whole set: %lld tests, %lld flag for every x(0)\n",
                static_cast<long long>(r.tests), static_cast<long long>(r.flagged));
  } else if (r.undecided_link) {
    const auto& u = *r.undecided_link;
    std::printf(
        "undecided at t = %.9g s: the link of agents %d and %d: distance in [%.9g, %.9g] over "
        "the set, radius %.9g (stopped there; --json gives the two witnesses)\n",
        events::to_seconds(u.time), u.i, u.j, u.min, u.max, u.radius);
  } else {
    const auto& u = *r.undecided;
    std::printf(
        "undecided at t = %.9g s: detector %d, neighbour %d: |r| in [%.6g, %.6g] over "
        "the set, threshold %.6g (stopped there; --json gives the two witnesses)\n",
        events::to_seconds(u.time), u.detector, u.neighbour, u.min, u.max, u.threshold);
  }
  std::printf("%-10s %-10s %-14s %s\n", "detector", "neighbour", "max |r|", "at t");
  for (const auto& p : r.pairs)
    std::printf("%-10d %-10d %-14.6g %.9g\n", p.detector, p.neighbour, p.max.value,
                events::to_seconds(p.max.time));
  std::printf("disagreement max %.6g at t = %.9g s; speed max %.6g at t = %.9g s\n",
              r.disagreement.value, events::to_seconds(r.disagreement.time), r.speed.value,
              events::to_seconds(r.speed.time));
}

void run_reach(const ReachArgs& a, const CLI::App& cmd) {
  const experiments::Scenario sc = experiments::load_scenario(a.scenario);
  experiments::reach::ReachOptions options;
  options.set = initial_set(a, cmd, sc);
  options.propagation = core::propagation_method(a.propagation).value();  // CLI11 checked it
  options.execution.threads = a.threads;
  if (cmd.count("--sample-dt")) {
    if (!(a.sample_dt > 0) || !std::isfinite(a.sample_dt) || events::from_seconds(a.sample_dt) < 1)
      throw core::InputError(core::kCommandLine, "--sample-dt", "seconds >= 1e-9");
    options.sample_dt = events::from_seconds(a.sample_dt);
  }
  options.keep_tests = !a.tests.empty();
  std::vector<std::pair<std::string, std::string>> files{{a.scenario, "the scenario"}};
  if (!a.box.empty()) files.emplace_back(a.box, "--box");
  if (!a.tests.empty()) files.emplace_back(a.tests, "--tests");
  if (!a.team.empty()) files.emplace_back(a.team, "--team");
  core::refuse_same_file(files);
  report_warnings(sc.warnings);
  const auto resolved = experiments::resolve(sc);
  std::optional<core::OutputFile> tests, team;
  if (!a.tests.empty()) tests.emplace(a.tests, "--tests");
  if (!a.team.empty()) team.emplace(a.team, "--team");
  const auto result = experiments::reach::reach(resolved, options);
  if (tests) {
    experiments::reach::write_test_envelopes(tests->stream(), result);
    tests->commit();
  }
  if (team) {
    experiments::reach::write_team_envelopes(team->stream(), result);
    team->commit();
  }
  const auto paper = a.no_paper
                         ? nlohmann::ordered_json()
                         : experiments::reach::paper_json(experiments::reach::paper_checks(sc));
  if (a.json) {
    auto out = experiments::reach::reach_json(result, *sc.simulation, options.set);
    if (!a.no_paper) out["paper"] = paper;
    std::cout << out.dump() << "\n";
  } else {
    print_text(result);
    for (const auto& [label, v] : paper.items())
      std::printf("%s for every x(0): %s\n", label.c_str(),
                  v.contains("not_applicable")
                      ? ("not applicable: " + v["not_applicable"].get<std::string>()).c_str()
                  : v["holds_for_all"].get<bool>()
                      ? ("holds; bound / exact max " + v["ratio"].dump()).c_str()
                      : "VIOLATED: see --json for the counterexample");
  }
}

}  // namespace

void add_reach_command(CLI::App& app) {
  auto args = std::make_shared<ReachArgs>();
  auto* cmd = app.add_subcommand(
      "reach",
      "Run a scenario for every initial state of a set at once: exact envelopes, certified "
      "decisions.\nExit status: 0 done (certified or not), 1 the run failed numerically, 2 bad "
      "input.");
  cmd->footer(kReachHelp);
  cmd->add_option("scenario", args->scenario, "Scenario JSON file")->required();
  cmd->add_option("--ball", args->ball,
                  "Every x(0) with ||x(0) - x̄(0)||_2 <= R (positions and velocities, every axis)");
  cmd->add_option("--box", args->box,
                  "Half-widths per coordinate: JSON {\"position\": W, \"velocity\": W} in the "
                  "scenario's agents form");
  cmd->add_flag("--positions-only", args->positions_only,
                "Only the positions vary (the velocities stay at the scenario's)");
  cmd->add_flag("--no-paper", args->no_paper,
                "Leave out the paper's bounds for every x(0) (their own attack-free run)");
  cmd->add_flag("--json", args->json, "Print the result as one JSON object (docs/reach.md)");
  cmd->add_option("--tests", args->tests,
                  "Write every residual test's range over the set to FILE.csv: "
                  "t,detector,neighbour,residual,min,max,threshold")
      ->check(kOutputName);
  cmd->add_option("--team", args->team,
                  "Write the team's envelopes to FILE.csv: t,spread,spread_max,speed,speed_max")
      ->check(kOutputName);
  cmd->add_option("--sample-dt", args->sample_dt,
                  "Seconds between the team's envelopes (default: horizon / 500)");
  cmd->add_option("--threads", args->threads, "Threads (results are identical for any count)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--propagation", args->propagation, "auto, dense, cascade or sparse")
      ->check(CLI::IsMember({"auto", "dense", "cascade", "sparse"}))
      ->capture_default_str();
  add_warnings_as_errors_flag(*cmd);
  cmd->callback([args, cmd] { run_reach(*args, *cmd); });
}

}  // namespace rescue::tools
