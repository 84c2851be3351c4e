// `rescue check --for-all`: the exact maxima over every unit x(0) against plain runs of
// unit initial states (soundness), the captured worst x(0) against a plain run
// (tightness), and a counterexample that a plain run reproduces.
#include <gtest/gtest.h>

#include "experiments/checks/parts.hpp"
#include "reach_support.hpp"
#include "support.hpp"

namespace rescue::reach_test {
namespace {

namespace ck = experiments::checks;

// The line team without its attacker and with observers that do not isolate: the run
// for_all_run makes, for one initial state.
json quiet_line() {
  json j = line_scenario();
  j.erase("attacks");
  j["detector"]["isolate"] = false;
  return j;
}

json unit_state(const Eigen::VectorXd& x) {
  const int n = static_cast<int>(x.size()) / 2;
  json p = json::array(), v = json::array();
  for (int i = 0; i < n; ++i) p.push_back(x[i]), v.push_back(x[n + i]);
  return {{"position", p}, {"velocity", v}};
}

constexpr events::Time kSample = 50'000'000;  // the detector's period: for_all_run's grid

TEST(ForAll, NoUnitInitialStateExceedsTheExactMaxima) {
  const auto resolved = experiments::resolve(parse(line_scenario()));
  const ck::RecordedRun sup = ck::for_all_run(resolved, 1.0);
  ASSERT_TRUE(sup.for_all);
  ASSERT_FALSE(sup.residuals.empty());
  std::map<std::tuple<events::Time, int, int>, double> residual_max;
  for (const auto& r : sup.residuals)
    residual_max[{events::from_seconds(r.t), r.detector, r.neighbour}] = r.r;
  std::mt19937_64 rng(21);
  std::normal_distribution<double> normal;
  int compared = 0;
  for (int k = 0; k < kPoints; ++k) {
    Eigen::VectorXd x(12);
    for (auto& e : x) e = normal(rng);
    x *= std::pow(std::uniform_real_distribution<double>(0, 1)(rng), 1.0 / 12) / x.norm();
    const PlainRun run = run_plain(with_initial_state(quiet_line(), unit_state(x)), kSample);
    for (const auto& s : sup.states) {
      const auto at = run.team.at(events::from_seconds(s.t));
      EXPECT_LE(at.first, s.spread * (1 + 1e-9) + 1e-15) << "t " << s.t;
      EXPECT_LE(at.second, s.speed * (1 + 1e-9) + 1e-15) << "t " << s.t;
    }
    for (const auto& [key, r] : run.residual) {
      EXPECT_LE(r, residual_max.at(key) * (1 + 1e-9) + 1e-15);
      ++compared;
    }
  }
  EXPECT_GT(compared, kPoints * 500);
}

TEST(ForAll, TheCapturedWorstUnitInitialStateAttainsEachMaximum) {
  const auto resolved = experiments::resolve(parse(line_scenario()));
  const ck::RecordedRun sup = ck::for_all_run(resolved, 1.0);
  const auto& s = sup.states[sup.states.size() / 3];
  const auto& r = sup.residuals[sup.residuals.size() / 2];
  for (const ck::Capture& at :
       {ck::Capture{s.t, ck::Capture::What::spread}, ck::Capture{s.t, ck::Capture::What::speed},
        ck::Capture{r.t, ck::Capture::What::residual, r.detector, r.neighbour}}) {
    const Eigen::VectorXd x = ck::worst_unit_x0(resolved, 1.0, at);
    EXPECT_NEAR(x.norm(), 1.0, 1e-12);
    const PlainRun run = run_plain(with_initial_state(quiet_line(), unit_state(x)), kSample);
    if (at.what == ck::Capture::What::residual) {
      EXPECT_NEAR(run.residual.at({events::from_seconds(r.t), r.detector, r.neighbour}), r.r,
                  1e-9 * r.r);
    } else {
      const auto team = run.team.at(events::from_seconds(s.t));
      const double got = at.what == ck::Capture::What::spread ? team.first : team.second;
      const double want = at.what == ck::Capture::What::spread ? s.spread : s.speed;
      EXPECT_NEAR(got, want, 1e-9 * want);
    }
  }
}

// A bound made to decay too fast (--lambda-x far above the paper's: the premise fails, the
// conclusion is still judged) is violated, and its counterexample, run plainly, leaves it.
TEST(ForAll, ACounterexampleReproducesItsViolationInAPlainRun) {
  const auto dir = test_support::scratch("for_all_counterexample");
  json scenario = line_scenario();
  scenario["control"]["gamma"] = 25.0;
  const std::string file = (dir / "line.json").string();
  std::ofstream(file) << scenario.dump();
  const auto c = test_support::run_rescue("check " + file + " --for-all --lambda-x 40 --json");
  ASSERT_EQ(c.status, 0) << c.err;
  const json report = json::parse(c.out);
  int seen = 0;
  for (const auto& check : report["checks"]) {
    if (check["label"] != "prop:convergence_PE_like" && check["label"] != "thm:detectability_local")
      continue;
    ASSERT_EQ(check["conclusion"], "violated") << check.dump();
    const json& ce = check["counterexample"];
    ASSERT_TRUE(ce.is_object()) << check.dump();
    const double t = ce["time"], bound = ce["bound"], value = ce["value"];
    EXPECT_GT(value, bound);
    json quiet = scenario;
    quiet.erase("attacks");
    quiet["detector"]["isolate"] = false;
    const PlainRun run = run_plain(with_initial_state(quiet, ce["x0"]), kSample);
    double got = 0;
    if (check["label"] == "thm:detectability_local") {
      const auto& w = check["worst_at"];
      got = run.residual.at(
          {events::from_seconds(t), w["detector"].get<int>(), w["neighbour"].get<int>()});
    } else {
      const auto team = run.team.at(events::from_seconds(t));
      got = check["worst_at"]["quantity"] == "position" ? team.first : team.second;
    }
    EXPECT_NEAR(got, value, 1e-9 * value);
    EXPECT_GT(got, bound);
    ++seen;
  }
  EXPECT_EQ(seen, 2);
}

// Both bounded checks hold for every x(0) of Example 1 with gamma raised above gamma_min,
// with the conservatism reported; the one-x(0) report does not carry it.
TEST(ForAll, ExampleOneWithGammaRaisedHoldsForEveryInitialState) {
  json j = test_support::read_json(test_support::paper("example1.json"));
  j["control"]["gamma"] = 25.0;
  const auto dir = test_support::scratch("for_all_example1");
  const std::string file = (dir / "example1.json").string();
  std::ofstream(file) << j.dump();
  const auto c = test_support::run_rescue("check " + file + " --for-all --json");
  ASSERT_EQ(c.status, 0) << c.err;
  const json report = json::parse(c.out);
  for (const auto& check : report["checks"]) {
    if (check["label"] != "prop:convergence_PE_like" && check["label"] != "thm:detectability_local")
      continue;
    EXPECT_EQ(check["status"], "holds") << check.dump();
    EXPECT_TRUE(check["counterexample"].is_null());
    const json& ratio = check["label"] == "thm:detectability_local" ? check["conservatism"]
                                                                    : check["conservatism"]["all"];
    EXPECT_GE(ratio["min"].get<double>(), 1.0);
  }
}

}  // namespace
}  // namespace rescue::reach_test
