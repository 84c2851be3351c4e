// "did you mean": the closest allowed name for a misspelt JSON key (the loaders'
// allow_only) or subcommand (the command line, at every level), suggested only when close.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/input_error.hpp"
#include "experiments/scenario/closest_name.hpp"
#include "experiments/scenario/json_reader.hpp"
#include "support.hpp"

using namespace rescue::test_support;
using rescue::experiments::closest_name;
using rescue::experiments::edit_distance;

TEST(EditDistance, CountsInsertionsDeletionsSubstitutionsAndSwaps) {
  EXPECT_EQ(edit_distance("horizn", "horizon"), 1u);
  EXPECT_EQ(edit_distance("horizon", "horizn"), 1u);
  EXPECT_EQ(edit_distance("hroizon", "horizon"), 1u);  // neighbours swapped
  EXPECT_EQ(edit_distance("hirizon", "horizon"), 1u);
  EXPECT_EQ(edit_distance("", "run"), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("same", "same"), 0u);
}

TEST(ClosestName, SuggestsOnlyWhatIsClose) {
  const std::vector<std::string> top = {"name",    "description", "horizon", "seed",    "agents",
                                        "control", "network",     "attacks", "detector"};
  EXPECT_EQ(closest_name("horizn", top), "horizon");
  EXPECT_EQ(closest_name("Horizon", top), "horizon");
  EXPECT_EQ(closest_name("detectr", top), "detector");
  EXPECT_EQ(closest_name("descriptoin", top), "description");
  EXPECT_EQ(closest_name("zzzz", top), std::nullopt);
  EXPECT_EQ(closest_name("samples", top), std::nullopt);
  // Two letters wrong of three is not close: "F" is no suggestion for "dt".
  EXPECT_EQ(closest_name("dt", {"F", "period"}), std::nullopt);
  EXPECT_EQ(closest_name("rn", {"run", "check", "graph"}), "run");
  // A third of a long name may be wrong.
  EXPECT_EQ(closest_name("smple_priod_s", {"sample_period"}), "sample_period");
  // The start of exactly one name.
  EXPECT_EQ(closest_name("gen", {"metrics", "generate", "pe"}), "generate");
  EXPECT_EQ(closest_name("s", {"show", "status"}), std::nullopt);
  EXPECT_EQ(closest_name("st", {"show", "status", "start"}), std::nullopt);
}

TEST(UnknownKey, NamesTheClosestAllowedKeyWhenThereIsOne) {
  using nlohmann::json;
  auto refusal = [](const json& j) {
    try {
      rescue::experiments::JsonReader(j, "f.json", "control").allow_only({"alpha", "gamma"});
    } catch (const rescue::core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refusal({{"alpah", 1}}),
            "f.json: control.alpah: unknown key \"alpah\" (did you mean \"alpha\"? allowed here: "
            "alpha, gamma)");
  EXPECT_EQ(refusal({{"beta", 1}}),
            "f.json: control.beta: unknown key \"beta\" (allowed here: alpha, gamma)");
}

// `rescue rn`, `rescue campaign report`, `rescue graph gen`: one line naming the word and
// the closest subcommand, exit 2, nothing on stdout (CLI11 alone: "A subcommand is
// required").
TEST(UnknownSubcommand, IsNamedAtEveryLevelWithTheClosestOne) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"rn", "unknown subcommand 'rn' (did you mean 'run'?)"},
      {"--log-level info chek x.json", "unknown subcommand 'chek' (did you mean 'check'?)"},
      {"campaign report DIR",
       "unknown subcommand 'report' (expected one of: run, show, status, plot)"},
      {"campaign shw DIR --run 1", "unknown subcommand 'shw' (did you mean 'show'?)"},
      {"graph gen pa-robust", "unknown subcommand 'gen' (did you mean 'generate'?)"},
      {"graph generate gnpp -n 5", "unknown subcommand 'gnpp' (did you mean 'gnp'?)"},
      {"scenario generat -o x.json", "unknown subcommand 'generat' (did you mean 'generate'?)"},
      {"reference exmaples", "unknown subcommand 'exmaples' (did you mean 'examples'?)"},
  };
  for (const auto& [args, message] : cases) {
    const Command r = run_rescue(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(r.err, "rescue: command line: " + message + "\n") << args;
    EXPECT_TRUE(r.out.empty()) << args << "\n" << r.out;
  }
}

TEST(UnknownSubcommand, LeavesOtherCommandLineMistakesToCli11) {
  const Command missing = run_rescue("campaign");
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(missing.err, "rescue: command line: A subcommand is required (see --help)\n");
  const Command option = run_rescue("run --no-such-option x.json");
  EXPECT_EQ(option.status, 2);
  EXPECT_EQ(option.err.find("unknown subcommand"), std::string::npos) << option.err;
}
