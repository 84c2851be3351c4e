// Scenario limits that a catalogue file cannot show: a list of 10^5 objects loaded whole,
// and refusals of inputs too large to ship. (How the load time grows with the list is a
// speed question, measured outside the tests: docs/scenario.md, "Input limits".)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/input_error.hpp"
#include "experiments/scenario/json_reader.hpp"
#include "experiments/scenario/scenario.hpp"
#include "support.hpp"

using namespace rescue;
using nlohmann::json;

namespace {

json four_agents() {
  return json::parse(R"({
    "name": "limits", "horizon": 1000.0,
    "agents": {"count": 4, "position": [0, 1, 2, 3], "velocity": [0, 0, 0, 0]},
    "control": {"alpha": 1.0, "gamma": 3.0},
    "network": {"modes": [{"edges": [[0, 1], [1, 2], [2, 3]]}, {"edges": [[0, 3]]}],
                "schedule": {"kind": "periodic", "dwell": [0.5, 0.5]}}
  })");
}

}  // namespace

// Every switch of a long explicit schedule is read, in order, through the strict parser's
// document builder (which replaced nlohmann's parse-with-callback, quadratic in a list's
// length).
TEST(ScenarioLimits, ALongExplicitScheduleLoadsEverySwitch) {
  json j = four_agents();
  json switches = json::array();
  for (int k = 0; k < 100'000; ++k) switches.push_back({{"time", k * 1e-3}, {"mode", k % 2}});
  j["network"]["schedule"] = {{"kind", "explicit"}, {"switches", switches}};
  const auto sc = experiments::scenario_from_text(j.dump(), "switches.json", ".");
  const auto& loaded = sc.simulation->topology.switches;
  ASSERT_EQ(loaded.size(), 100'000u);
  EXPECT_EQ(loaded[99'999].first, 99'999'000'000);
  EXPECT_EQ(loaded[99'999].second, 1);
}

// The strict parser still refuses what it refused, naming the JSON path.
TEST(ScenarioLimits, TheStrictJsonParserNamesDuplicateKeysAndDepth) {
  auto message = [](const std::string& text) {
    try {
      experiments::parse_json_text(text, "t.json");
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message(R"({"a": [{"b": 1}, {"b": 2, "b": 3}]})"),
            "t.json: a[1].b: duplicate key \"b\"");
  std::string deep;  // the 65 enclosing arrays of the 66th
  for (int k = 0; k < 65; ++k) deep += "[0]";
  EXPECT_EQ(message(std::string(70, '[') + std::string(70, ']')),
            "t.json: " + deep + ": nesting deeper than 64 levels");
  EXPECT_EQ(message(R"({"a": [1, 2, 1e400]})"),
            "t.json: a[2]: invalid JSON: number overflow parsing '1e400' (numbers must be "
            "finite doubles)");
  EXPECT_NE(message(R"({"a": 1} x)").find("t.json: line 1, column 10: invalid JSON"),
            std::string::npos);
  EXPECT_EQ(experiments::parse_json_text(R"({"a": [{"b": [1, {"c": null}]}], "d": "e"})", "t.json"),
            json::parse(R"({"a": [{"b": [1, {"c": null}]}], "d": "e"})"));
}

// 41 attackers naming one samples file of 5e6 rows: the 41st naming passes the 2e8 events
// (each sample time after 0 is one), refused at its file before any attack is built (the
// samples were read once, not copied 40 times).
TEST(ScenarioLimits, SamplesPastTheEventLimitAreRefusedAtTheNamingThatPassesIt) {
  const auto dir = std::filesystem::temp_directory_path() / "rescue_scenario_limits";
  std::filesystem::create_directories(dir);
  {
    std::ofstream csv(dir / "rows.csv");
    csv << "time,value\n";
    std::string block;
    for (int k = 0; k < 5'000'000; ++k) {
      block += std::to_string(k / 1000) + "." + std::to_string(1000 + k % 1000).substr(1) + ",1\n";
      if (block.size() > (1 << 20)) csv << block, block.clear();
    }
    csv << block;
  }
  json j = four_agents();
  j["agents"] = {{"count", 42},
                 {"position", json(std::vector<int>(42, 0))},
                 {"velocity", json(std::vector<int>(42, 0))}};
  j["network"]["modes"] = json::array({{{"generate", {{"kind", "complete"}}}}});
  j["network"]["schedule"] = {{"kind", "periodic"}, {"dwell", {1.0}}};
  for (int a = 0; a < 41; ++a)
    j["attacks"].push_back({{"agent", a},
                            {"mode", "replace"},
                            {"start", 0.0},
                            {"signal", {{"kind", "samples"}, {"file", "rows.csv"}}}});
  try {
    experiments::scenario_from_text(j.dump(), "many.json", dir);
    ADD_FAILURE() << "accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where(), "attacks[40].signal.file");
    EXPECT_NE(e.expected().find("more than 2e8 sample times after 0"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove_all(dir);
}
