// Seeds as JSON strings: every output that holds a seed writes it as the string of its
// decimal digits ("seed": "18446744073709551615"), because readers that hold every JSON
// number as a double (jq, JavaScript, Python's json with parse_int=float) change integers
// above 2^53; every reader accepts a JSON integer or such a string, and refuses anything
// else at its JSON path.
#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.hpp"
#include "experiments/scenario/json_reader.hpp"
#include "support.hpp"

using namespace rescue::test_support;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// The document as a reader of doubles gives it back (jq 1.6: every number a double,
// integral ones printed without a fraction).
json through_doubles(const json& j) {
  if (j.is_object() || j.is_array()) {
    json out = j;
    for (auto& v : out) v = through_doubles(v);
    return out;
  }
  if (!j.is_number_integer()) return j;
  const double d = j.get<double>();
  if (std::abs(d) < 9.2e18) return json(static_cast<std::int64_t>(d));
  return json(d);  // 2^64 - 1 became 2^64: written 1.8446744073709552e+19
}

std::string fingerprint_of_run(const fs::path& scenario) {
  const Command r = run_rescue("run " + scenario.string());
  EXPECT_EQ(r.status, 0) << r.err;
  return r.status == 0 ? json::parse(r.out).at("fingerprint").get<std::string>() : "";
}

fs::path write(const fs::path& file, const json& j) {
  std::ofstream(file) << j.dump(1);
  return file;
}

// The walkthrough's scenario with Bernoulli DoS, so that its runs depend on the seed.
json seeded_first() {
  json s = read_json(source_dir() + "/docs/examples/first.json");
  s["network"]["dos"] = {{"bernoulli", {{"trials", 40}, {"p", 0.4}}}};
  return s;
}

std::string refusal(const json& seed) {
  const json scenario = {{"seed", seed}};
  try {
    rescue::experiments::JsonReader(scenario, "s.json").at("seed").seed();
  } catch (const rescue::core::InputError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST(SeedReader, AcceptsAnIntegerOrTheStringOfItsDigits) {
  auto read = [](const json& seed) {
    const json scenario = {{"seed", seed}};
    return rescue::experiments::JsonReader(scenario, "s.json").at("seed").seed();
  };
  EXPECT_EQ(read(0), 0u);
  EXPECT_EQ(read(18446744073709551615ull), 18446744073709551615ull);
  EXPECT_EQ(read("18446744073709551615"), 18446744073709551615ull);
  EXPECT_EQ(read("0"), 0u);
  EXPECT_EQ(read("9007199254740993"), 9007199254740993ull);  // 2^53 + 1, no double holds it
}

TEST(SeedReader, RefusesAnythingElseAtItsPath) {
  const std::string expected =
      "s.json: seed: expected a non-negative integer (at most 18446744073709551615), or a "
      "string of its decimal digits, got ";
  for (const json& bad :
       {json("-5x"), json(""), json("-5"), json("18446744073709551616"), json("007"), json(" 5"),
        json("5 "), json("+5"), json("0x10"), json("1e3"), json(-5), json(1.5),
        json(1.8446744073709552e19), json(true), json(nullptr), json::array({1})})
    EXPECT_EQ(refusal(bad), expected + bad.dump()) << bad.dump();
}

TEST(SeedInScenario, AStringIsTheSameSeedAsTheInteger) {
  const fs::path dir = scratch("seed_string");
  json s = seeded_first();
  s["seed"] = 18446744073709551615ull;
  const std::string as_integer = fingerprint_of_run(write(dir / "integer.json", s));
  s["seed"] = "18446744073709551615";
  EXPECT_EQ(fingerprint_of_run(write(dir / "string.json", s)), as_integer);
  s["seed"] = "18446744073709551614";  // the seed matters: another one is another run
  EXPECT_NE(fingerprint_of_run(write(dir / "other.json", s)), as_integer);
  // Generated graphs and placements take their own seeds in the same two forms.
  s["agents"]["position"] = {{"generate", "unit_cube"}, {"seed", "18446744073709551615"}};
  s["network"]["modes"][1] = {
      {"generate", {{"kind", "erdos_renyi"}, {"p", 0.6}, {"seed", "18446744073709551615"}}}};
  const std::string strings = fingerprint_of_run(write(dir / "strings.json", s));
  s["agents"]["position"]["seed"] = 18446744073709551615ull;
  s["network"]["modes"][1]["generate"]["seed"] = 18446744073709551615ull;
  EXPECT_EQ(fingerprint_of_run(write(dir / "integers.json", s)), strings);
  s["network"]["modes"][1]["generate"]["seed"] = "-1";
  const Command r = run_rescue("run " + write(dir / "bad.json", s).string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("network.modes[1].generate.seed: expected a non-negative integer"),
            std::string::npos)
      << r.err;
  fs::remove_all(dir);
}

// `scenario generate --seed 2^64-1` writes the seed as a string: through a reader of
// doubles the file still runs as written.
TEST(SeedInGeneratedScenario, SurvivesAReaderOfDoubles) {
  const fs::path dir = scratch("seed_generated");
  const Command r = run_rescue(
      "scenario generate --agents 30 --degree 4 --modes 2 --horizon 5 --events 40 --adversaries "
      "2 --seed 18446744073709551615 -o " +
      (dir / "big.json").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const json written = read_json((dir / "big.json").string());
  EXPECT_EQ(written["seed"], "18446744073709551615");
  EXPECT_EQ(fingerprint_of_run(write(dir / "jq.json", through_doubles(written))),
            fingerprint_of_run(dir / "big.json"));
  fs::remove_all(dir);
}

// `rescue campaign show DIR --run K | jq . > r.json; rescue run r.json` reruns the run:
// the row's fingerprint, for a campaign of seed 2^64 - 1 whose runs depend on their seeds.
TEST(SeedInCampaignShow, SurvivesAReaderOfDoubles) {
  const fs::path dir = scratch("seed_campaign");
  write(dir / "first.json", seeded_first());
  const json campaign = {{"name", "seeds"},
                         {"scenario", "first.json"},
                         {"repetitions", 3},
                         {"seed", 18446744073709551615ull}};
  const Command ran = run_rescue("campaign run " + write(dir / "c.json", campaign).string() +
                                 " --out " + (dir / "out").string() + " --quiet");
  ASSERT_EQ(ran.status, 0) << ran.err;
  std::ifstream csv(dir / "out" / "results.csv");
  std::string header, row;
  std::getline(csv, header);
  std::size_t column = 0;
  for (std::size_t k = 0; k < header.find(",fingerprint,"); ++k) column += header[k] == ',';
  for (int run = 0; run < 3; ++run) {
    ASSERT_TRUE(std::getline(csv, row));
    std::vector<std::string> fields(1);
    for (char c : row) {
      if (c == ',')
        fields.emplace_back();
      else
        fields.back().push_back(c);
    }
    const Command shown =
        run_rescue("campaign show " + (dir / "out").string() + " --run " + std::to_string(run));
    ASSERT_EQ(shown.status, 0) << shown.err;
    const json scenario = json::parse(shown.out);
    EXPECT_TRUE(scenario["seed"].is_string()) << scenario["seed"];
    EXPECT_EQ(scenario["seed"].get<std::string>(), fields[3]);  // results.csv's seed column
    const fs::path jq =
        write(dir / ("run-" + std::to_string(run) + ".json"), through_doubles(scenario));
    EXPECT_EQ(fingerprint_of_run(jq), fields[column + 1]) << "run " << run;
  }
  fs::remove_all(dir);
}
