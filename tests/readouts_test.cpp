// Outputs never change the run (docs/model.md, "What a run records does not change it"):
// with and without samples at several periods, traces and residual files, every paper
// example and every proximity scenario applies the same events at the same nanoseconds,
// with the same fingerprint, detections and final state, bit for bit. Runs are cut to
// their first 10 s, teams of more than 20 agents to 4 s: Example 2's 150 s at a 0.7 ms
// sample period would format 36 million numbers, and its first 4 s already hold 28
// detections and isolations, observer resets and four DoS windows.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiments/run/run.hpp"
#include "support.hpp"

using namespace rescue;
using nlohmann::json;

namespace {

struct Outputs {
  events::Time sample_dt = 0;  // 0: no samples
  bool trace = false, residuals = false;
};

struct Recorded {
  json summary;
  std::string trace;
};

Recorded run(const experiments::Scenario& scenario, const Outputs& out) {
  std::ostringstream trace, samples, residuals;
  experiments::RunOptions options;
  if (out.sample_dt > 0) {
    options.samples = &samples;
    options.sample_dt = out.sample_dt;
  }
  if (out.trace) options.trace = &trace;
  if (out.residuals) options.residuals = &residuals;
  Recorded r{json(experiments::run_scenario(scenario, options)), trace.str()};
  if (out.sample_dt > 0) {
    EXPECT_FALSE(samples.str().empty());
  }
  return r;
}

// What the dynamics decided: everything of the summary but the wall time and provenance.
json decided(json summary) {
  summary.erase("wall_time_s");
  summary.erase("provenance");
  return summary;
}

std::vector<std::string> scenario_files() {
  std::vector<std::string> files;
  const std::string root = test_support::source_dir();
  for (const auto& dir : {root + "/experiments/paper", root + "/tests/data/proximity"})
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".json") files.push_back(e.path().string());
  files.push_back(root + "/docs/examples/proximity.json");
  std::sort(files.begin(), files.end());
  return files;
}

class Readouts : public testing::TestWithParam<std::string> {};

TEST_P(Readouts, NeverChangeWhatTheRunApplies) {
  std::ifstream in(GetParam());
  json j = json::parse(in);
  const double longest = j["agents"]["count"].get<int>() > 20 ? 4.0 : 10.0;
  const double cut = std::min(j["horizon"].get<double>(), longest);
  j["horizon"] = cut;
  if (j["network"].contains("dos") && j["network"]["dos"].contains("windows")) {
    json kept = json::array();
    for (json w : j["network"]["dos"]["windows"])
      if (w[0].get<double>() < cut) {
        w[1] = std::min(w[1].get<double>(), cut);
        kept.push_back(w);
      }
    j["network"]["dos"]["windows"] = kept;
  }
  const experiments::Scenario scenario =
      experiments::parse_scenario(j, GetParam(), std::filesystem::path(GetParam()).parent_path());
  const Recorded plain = run(scenario, {});
  const Recorded traced = run(scenario, {.trace = true, .residuals = true});
  EXPECT_EQ(decided(plain.summary).dump(), decided(traced.summary).dump());
  for (events::Time dt : {2'000'000, 700'000, 10'000'000}) {
    SCOPED_TRACE("sample_dt " + std::to_string(dt) + " ns");
    const Recorded sampled = run(scenario, {.sample_dt = dt});
    EXPECT_EQ(decided(plain.summary).dump(), decided(sampled.summary).dump());
    const Recorded all = run(scenario, {.sample_dt = dt, .trace = true, .residuals = true});
    EXPECT_EQ(decided(plain.summary).dump(), decided(all.summary).dump());
    EXPECT_EQ(traced.trace, all.trace);  // every event, its nanosecond and its state norm
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, Readouts, testing::ValuesIn(scenario_files()),
                         [](const testing::TestParamInfo<std::string>& p) {
                           std::string name = std::filesystem::path(p.param).stem().string();
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

}  // namespace
