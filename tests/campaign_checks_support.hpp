#pragma once
// Shared by the campaign checks suites (campaign_checks_test.cpp, campaign_checks_e2e_test.cpp):
// a campaign of generated graphs, and reading results.csv.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "support.hpp"

namespace rescue::test_support::checks_support {

using nlohmann::ordered_json;

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// results.csv as rows of fields (no field of these campaigns holds a comma or a quote but
// the error column, which the tests below read only when they expect one).
inline std::vector<std::vector<std::string>> csv_rows(const std::filesystem::path& csv) {
  std::istringstream in(slurp(csv));
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields(1);
    bool quoted = false;
    for (char c : line) {
      if (c == '"')
        quoted = !quoted;
      else if (c == ',' && !quoted)
        fields.emplace_back();
      else
        fields.back() += c;
    }
    rows.push_back(fields);
  }
  return rows;
}

inline std::string column(const std::vector<std::vector<std::string>>& rows, std::size_t run,
                          const std::string& name) {
  const auto& header = rows.at(0);
  const auto it = std::find(header.begin(), header.end(), name);
  EXPECT_NE(it, header.end()) << name;
  if (it == header.end()) return "<no column " + name + ">";
  return rows.at(run + 1).at(static_cast<std::size_t>(it - header.begin()));
}

inline std::string rows_without_wall_time(const std::filesystem::path& csv) {
  std::istringstream in(slurp(csv));
  std::string out;
  for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

// A 10-agent scenario whose two modes are generated from the run's seed (so every run has
// its own graphs), periodic switching, Bernoulli DoS, one ramp attack template.
inline ordered_json generated_scenario() {
  return {
      {"name", "generated"},
      {"horizon", 6.0},
      {"agents",
       {{"count", 10},
        {"position", {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}},
        {"velocity", {0, 0, 0, 0, 0, 0, 0, 0, 0, 0}}}},
      {"control", {{"alpha", 1.0}, {"gamma", 3.0}}},
      {"network",
       {{"modes",
         {{{"generate", {{"kind", "erdos_renyi"}, {"p", 0.5}}}},
          {{"generate", {{"kind", "random_geometric"}, {"radius", 0.6}}}}}},
        {"schedule", {{"kind", "periodic"}, {"dwell", {0.5, 0.5}}}},
        {"dos", {{"bernoulli", {{"trials", 30}, {"p", 0.2}}}}}}},
      {"attacks",
       {{{"agent", 0},
         {"mode", "replace"},
         {"start", 0.0},
         {"signal", {{"kind", "ramp"}, {"slope", 0.3}}}}}},
      {"detector", {{"kind", "two_hop"}, {"threshold", {{"kind", "constant"}, {"value", 0.95}}}}}};
}

inline ordered_json generated_campaign(const ordered_json& checks, int repetitions) {
  ordered_json c = {{"name", "checks"},
                    {"scenario", generated_scenario()},
                    {"repetitions", repetitions},
                    {"seed", 3},
                    {"placement", {{"kind", "random_f_total"}, {"F", 2}}}};
  if (!checks.is_null()) c["checks"] = checks;
  return c;
}

inline std::filesystem::path write(const std::filesystem::path& dir, const ordered_json& campaign) {
  const auto file = dir / "campaign.json";
  std::ofstream(file) << campaign.dump(1);
  return file;
}

}  // namespace rescue::test_support::checks_support
