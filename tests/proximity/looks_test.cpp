// A detector's residual tests only look (Context::schedule_look): until one detects, the
// events of the dynamics and the states they see do not depend on how often it tests.
// The cases run a proximity team under DoS, packet loss and an attacker with a two-hop
// detector that never fires (a threshold far above every residual), at sample periods
// from 0.7 ms to 50 ms and with no detector, with each propagator: every event that is
// not a residual test, its nanosecond and its links, and the final state bit for bit,
// must be those of the run whose detector tests least often; and the three propagators
// find every link change at the same nanosecond.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "experiments/run/run.hpp"

using namespace rescue;
using nlohmann::json;

namespace {

json team(double sample_period) {
  json detector = {{"kind", "two_hop"},
                   {"hv", 2.0},
                   {"sample_period", sample_period},
                   {"threshold", {{"kind", "constant"}, {"value", 1e9}}},
                   {"isolate", true}};
  return json{
      {"name", "looks"},
      {"horizon", 3.0},
      {"seed", 11},
      {"agents",
       {{"count", 6},
        {"position", {0.0, 0.8, 1.7, 2.5, 3.3, 4.4}},
        {"velocity", {0.3, 0.0, -0.2, 0.1, 0.0, 0.0}}}},
      {"control", {{"alpha", 1.0}, {"gamma", 3.0}}},
      {"network",
       {{"schedule", {{"kind", "proximity"}, {"radius", 1.0}}},
        {"dos", {{"windows", {{0.4, 0.55}, {1.3, 1.31}}}}},
        {"packet_loss", {{"kind", "bernoulli"}, {"p", 0.1}, {"slot", 0.05}}}}},
      // The attacker swings 0.68 m towards the team and back, 1.5 times a second.
      {"attacks",
       {{{"agent", 5},
         {"mode", "replace"},
         {"start", 0.0},
         {"signal",
          {{"kind", "sinusoid"}, {"amplitude", -60.0}, {"frequency", 1.5}, {"phase", M_PI / 2}}}}}},
      {"detector", detector}};
}

struct Dynamics {
  std::vector<std::string> events;  // every applied event but the residual tests' own
  std::string final_state;
  std::vector<std::int64_t> link_times;  // t_ns of each link_up and link_down
  std::int64_t samples = 0;
};

Dynamics run(const json& scenario, core::PropagationMethod method) {
  const experiments::Scenario sc =
      experiments::parse_scenario(scenario, "<test>", std::filesystem::current_path());
  std::ostringstream trace;
  experiments::RunOptions options;
  options.trace = &trace;
  options.propagation = method;
  const json summary = json(experiments::run_scenario(sc, options));
  Dynamics out;
  out.final_state = summary["final_state"].dump();
  std::istringstream lines(trace.str());
  for (std::string line; std::getline(lines, line);) {
    const json e = json::parse(line);  // with the state's norm at the event
    const std::string type = e["type"];
    if (type == "detector_sample") {
      ++out.samples;
      continue;
    }
    if (type == "link_up" || type == "link_down") out.link_times.push_back(e["t_ns"]);
    out.events.push_back(e.dump());
  }
  return out;
}

}  // namespace

TEST(Looks, ResidualTestsThatDetectNothingMoveNoEventOfTheDynamics) {
  std::vector<std::int64_t> dense_links;
  for (const auto method : {core::PropagationMethod::dense, core::PropagationMethod::cascade,
                            core::PropagationMethod::sparse}) {
    SCOPED_TRACE("propagation " + std::to_string(static_cast<int>(method)));
    const Dynamics base = run(team(0.05), method);
    ASSERT_GE(base.link_times.size(), 12u) << "a case without link events tests nothing";
    // Crossings at ordinary speeds: every propagator finds each at the same nanosecond.
    if (dense_links.empty()) dense_links = base.link_times;
    EXPECT_EQ(base.link_times, dense_links);
    for (const double period : {0.0007, 0.001, 0.003, 0.0101}) {
      SCOPED_TRACE("sample_period " + std::to_string(period));
      const Dynamics d = run(team(period), method);
      EXPECT_GT(d.samples, base.samples);
      ASSERT_EQ(d.events.size(), base.events.size());
      for (std::size_t k = 0; k < d.events.size(); ++k) EXPECT_EQ(d.events[k], base.events[k]);
      EXPECT_EQ(d.final_state, base.final_state);
    }
  }
}
