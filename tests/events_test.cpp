// events/: the loop's exactness against closed forms, invariants, schedules and ordering.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "events/geofence.hpp"
#include "events/schedules.hpp"
#include "support.hpp"

using namespace rescue;
using events::from_seconds;
using events::SimulationSpec;

namespace {

std::shared_ptr<SimulationSpec> spec_for(int n, core::EdgeList edges, double horizon) {
  auto s = std::make_shared<SimulationSpec>();
  s->horizon = from_seconds(horizon);
  s->protocol = {n, 1.0, 3.0, false};
  s->position.resize(n);
  s->velocity.assign(n, 0.0);
  s->formation.assign(n, 0.0);
  for (int i = 0; i < n; ++i) s->position[i] = i + 1.0;
  s->topology.modes = {std::move(edges)};
  s->topology.dwell = {s->horizon};
  return s;
}

// Records the state after every applied event and at every state sample.
struct Recorder : events::TraceSink {
  struct Row {
    double t;
    Eigen::VectorXd p, v;
    std::string type;
  };
  std::vector<Row> rows;
  void grab(const events::Context& c, std::string type) {
    const int n = c.spec().agents();
    Row r{events::to_seconds(c.now()), Eigen::VectorXd(n), Eigen::VectorXd(n), std::move(type)};
    for (int i = 0; i < n; ++i) {
      r.p[i] = c.position(i);
      r.v[i] = c.velocity(i);
    }
    rows.push_back(std::move(r));
  }
  void applied(const events::AppliedEvent& e, const events::Context& c) override {
    grab(c, std::string(events::name(e.type)));
  }
  void sample(const events::Context& c) override { grab(c, "sample"); }
};

struct Outcome {
  Eigen::VectorXd p, v;
  std::map<std::string, std::int64_t> counts;
  std::string fingerprint;
  Recorder rec;
};

Outcome simulate(std::shared_ptr<const SimulationSpec> spec,
                 core::PropagationMethod method = core::PropagationMethod::dense,
                 events::Time sample_dt = 0) {
  events::Simulator sim(spec, core::make_propagator(method));
  auto schedules = events::make_schedules(*spec);
  for (auto& s : schedules) sim.add(*s);
  Outcome run;
  std::unique_ptr<events::StateSampler> sampler;
  if (sample_dt > 0) {
    sampler = std::make_unique<events::StateSampler>(sample_dt);
    sim.add(*sampler);
  }
  sim.set_trace(&run.rec);
  sim.run();
  const int n = spec->agents();
  run.p.resize(n);
  run.v.resize(n);
  for (int i = 0; i < n; ++i) {
    run.p[i] = sim.context().position(i);
    run.v[i] = sim.context().velocity(i);
  }
  run.counts = events::counts_by_name(sim.context().event_counts());
  run.fingerprint = sim.context().fingerprint();
  return run;
}

Eigen::VectorXd vec(const std::vector<double>& x) {
  return Eigen::Map<const Eigen::VectorXd>(x.data(), x.size());
}

}  // namespace

TEST(Exactness, FixedGraphMatchesModalSolution) {
  auto spec = spec_for(5, {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {0, 4}, {1, 3}}, 7.3);
  spec->velocity = {0.5, -1, 0, 2, 0.25};
  for (auto method : {core::PropagationMethod::dense, core::PropagationMethod::sparse}) {
    Outcome r = simulate(spec, method, from_seconds(0.37));
    Eigen::VectorXd p = vec(spec->position), v = vec(spec->velocity);
    test_support::modal_step(
        test_support::laplacian(5, {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {0, 4}, {1, 3}}), 1.0, 3.0, 7.3,
        p, v);
    EXPECT_LT((r.p - p).lpNorm<Eigen::Infinity>(), 1e-12);
    EXPECT_LT((r.v - v).lpNorm<Eigen::Infinity>(), 1e-12);
  }
}

TEST(Exactness, AttackFreeConsensusConservesTheInvariantThroughSwitchesAndDos) {
  auto spec = spec_for(6, {{0, 1}, {2, 3}, {4, 5}}, 12.0);
  spec->topology.modes.push_back({{1, 2}, {3, 4}, {0, 5}});
  spec->topology.modes.push_back({});
  spec->topology.dwell = {from_seconds(0.3), from_seconds(0.45), from_seconds(0.2)};
  spec->velocity = {1.0, -0.5, 0.25, 0.0, 2.0, -3.0};
  spec->formation = {0.0, 1.0, 2.0, 3.0, 4.0, 5.0};
  spec->dos.windows = {{from_seconds(1.0), from_seconds(1.5), {}},
                       {from_seconds(1.5), from_seconds(2.2), {}},
                       {from_seconds(4.0), from_seconds(6.0), {{0, 1}}}};
  const double gamma = spec->protocol.gamma;
  auto invariant = [&](const Eigen::VectorXd& p, const Eigen::VectorXd& v) {
    return p.mean() + v.mean() / gamma;
  };
  const double want = invariant(vec(spec->position) - vec(spec->formation), vec(spec->velocity));
  Outcome r = simulate(spec, core::PropagationMethod::dense, from_seconds(0.05));
  ASSERT_GT(r.rec.rows.size(), 200u);
  for (const auto& row : r.rec.rows)
    EXPECT_NEAR(invariant(row.p, row.v), want, 1e-12 * std::abs(want)) << row.t;
  int switches = 1;  // the initial mode at t = 0, then one per dwell boundary before the horizon
  const double dwell[] = {0.3, 0.45, 0.2};
  for (double t = dwell[0]; t < 12.0 - 1e-9; t += dwell[(switches - 1) % 3]) ++switches;
  EXPECT_EQ(r.counts["mode_switch"], switches);
  EXPECT_EQ(r.counts["dos_start"], 3);
}

TEST(Exactness, RampAttackOnTwoAgentsMatchesHandDerivedClosedForm) {
  // Agent 1 adds u = a t: S = p0 + p1 obeys S'' + g S' = a t, D = p0 - p1 obeys D'' + g D' + 2 al D
  // = -a t.
  const double a = 0.7, al = 1.0, g = 3.0, T = 4.2;
  auto spec = spec_for(2, {{0, 1}}, T);
  spec->position = {1.0, -0.5};
  spec->velocity = {0.3, 0.1};
  spec->attacks = {
      {1, core::AttackMode::additive, 0, {core::Signal{core::Polynomial{{0.0, a}}}}, {}}};
  Outcome r = simulate(spec);
  const double S0 = 0.5, V0 = 0.4, D0 = 1.5, W0 = 0.2;
  const double C2 = -(V0 + a / (g * g)) / g, C1 = S0 - C2;
  const double S = a / (2 * g) * T * T - a / (g * g) * T + C1 + C2 * std::exp(-g * T);
  const double A = -a / (2 * al),
               B = g * a / (4 * al * al);  // particular D = A t + B; roots -1, -2
  const double K2 = (A - W0) - (D0 - B), K1 = (D0 - B) - K2;
  const double D = A * T + B + K1 * std::exp(-T) + K2 * std::exp(-2 * T);
  EXPECT_NEAR(r.p[0], (S + D) / 2, 1e-12);
  EXPECT_NEAR(r.p[1], (S - D) / 2, 1e-12);
}

TEST(Exactness, ReplaceAttackerIsAnUndampedDoubleIntegrator) {
  auto spec = spec_for(3, {{0, 1}, {1, 2}}, 5.0);
  spec->attacks = {{2,
                    core::AttackMode::replace,
                    from_seconds(1.25),
                    {core::Signal{core::Polynomial{{0.2, 0.5}}}},
                    {}}};
  Outcome r = simulate(spec);
  // Before 1.25 s agent 2 follows consensus; after, p'' = 0.2 + 0.5 s exactly.
  Recorder::Row at_start;
  for (const auto& row : r.rec.rows)
    if (row.type == "attack_start") at_start = row;
  const double s = 5.0 - 1.25;
  const double want = at_start.p[2] + at_start.v[2] * s + 0.2 * s * s / 2 + 0.5 * s * s * s / 6;
  EXPECT_NEAR(r.p[2], want, 1e-11);
  EXPECT_NEAR(r.v[2], at_start.v[2] + 0.2 * s + 0.25 * s * s, 1e-11);
}

TEST(Exactness, FeedbackAttackTracksItsReferenceExactly) {
  // An isolated replace-mode attacker with u = ff - kp (p - p(0) - A sin wt) - kv (v - A w cos wt)
  // and ff = -A w^2 sin wt follows p = p(0) + A sin wt when v(0) = A w.
  const double A = 2.0, f = 0.3, w = 2 * std::numbers::pi * f;
  auto spec = spec_for(2, {}, 9.0);
  spec->velocity = {0.0, A * w};
  events::Feedback fb{1.5, 0.7, core::Signal{core::Sinusoid{A, f, 0}},
                      core::Signal{core::Sinusoid{A * w, f, std::numbers::pi / 2}},
                      core::Signal{core::Sinusoid{-A * w * w, f, 0}}};
  spec->attacks = {{1, core::AttackMode::replace, 0, {fb}, {}}};
  Outcome r = simulate(spec);
  EXPECT_NEAR(r.p[1], 2.0 + A * std::sin(w * 9.0), 1e-11);
  EXPECT_NEAR(r.v[1], A * w * std::cos(w * 9.0), 1e-11);
}

TEST(Exactness, SampledSignalIsPiecewiseLinearWithAnEventPerSample) {
  auto spec = spec_for(1, {}, 3.0);
  core::Samples s{{0.0, 1.0, 2.0}, {1.0, -1.0, 0.5}};
  spec->attacks = {{0, core::AttackMode::replace, 0, {core::Signal{s}}, {}}};
  Outcome r = simulate(spec);
  // Integrate u twice by hand: segments u = 1 - 2s on [0,1), u = -1 + 1.5 (s-1) on [1,2), 0.5
  // after.
  double p = 1.0, v = 0.0;
  auto seg = [&](double u0, double slope, double h) {
    p += v * h + u0 * h * h / 2 + slope * h * h * h / 6;
    v += u0 * h + slope * h * h / 2;
  };
  seg(1.0, -2.0, 1.0);
  seg(-1.0, 1.5, 1.0);
  seg(0.5, 0.0, 1.0);
  EXPECT_NEAR(r.p[0], p, 1e-13);
  EXPECT_NEAR(r.v[0], v, 1e-13);
  EXPECT_EQ(r.counts["attack_segment"], 2);
}

TEST(Schedules, BackToBackDosWindowsCauseNoNetworkChangeAtTheBoundary) {
  auto spec = spec_for(3, {{0, 1}, {1, 2}}, 3.0);
  spec->dos.windows = {{from_seconds(1.0), from_seconds(1.5), {}},
                       {from_seconds(1.5), from_seconds(2.0), {}}};
  struct Counter : events::Participant {
    std::vector<double> changes;
    void network_changed(events::Context& c) override {
      changes.push_back(events::to_seconds(c.now()));
    }
  } counter;
  events::Simulator sim(spec, core::make_dense_propagator());
  auto schedules = events::make_schedules(*spec);
  for (auto& s : schedules) sim.add(*s);
  sim.add(counter);
  sim.run();
  EXPECT_EQ(counter.changes, (std::vector<double>{0.0, 1.0, 2.0}));
}

TEST(Schedules, PeriodicModesAreRightContinuous) {
  auto spec = spec_for(3, {{0, 1}}, 2.0);
  spec->topology.modes.push_back({{1, 2}});
  spec->topology.dwell = {from_seconds(0.5), from_seconds(0.25)};
  struct Watch : events::Participant {
    std::vector<std::pair<double, core::EdgeList>> seen;
    void network_changed(events::Context& c) override {
      seen.emplace_back(events::to_seconds(c.now()), c.network().edges());
    }
  } watch;
  events::Simulator sim(spec, core::make_dense_propagator());
  auto schedules = events::make_schedules(*spec);
  for (auto& s : schedules) sim.add(*s);
  sim.add(watch);
  sim.run();
  // Changes at 0, 0.5, 0.75, 1.25, 1.5; the switch at 2.0 is the horizon: not applied.
  ASSERT_EQ(watch.seen.size(), 5u);
  EXPECT_EQ(watch.seen[1].first, 0.5);
  EXPECT_EQ(watch.seen[1].second, (core::EdgeList{{1, 2}}));
  EXPECT_EQ(watch.seen[2].first, 0.75);
  EXPECT_EQ(watch.seen[2].second, (core::EdgeList{{0, 1}}));
  EXPECT_EQ(watch.seen[4].first, 1.5);
}

TEST(Schedules, BernoulliDosIsSeededAndMergesConsecutiveSlots) {
  auto spec = spec_for(2, {{0, 1}}, 10.0);
  spec->dos.bernoulli = events::DosSpec::Bernoulli{100, 0.3, {}};
  spec->seed = 42;
  const auto w1 = events::dos_windows(*spec), w2 = events::dos_windows(*spec);
  ASSERT_FALSE(w1.empty());
  events::Time down = 0;
  for (std::size_t k = 0; k < w1.size(); ++k) {
    EXPECT_EQ(w1[k].start, w2[k].start);
    EXPECT_EQ(w1[k].start % from_seconds(0.1), 0);
    if (k > 0) {
      EXPECT_LT(w1[k - 1].end, w1[k].start);  // merged: never touching
    }
    down += w1[k].end - w1[k].start;
  }
  EXPECT_NEAR(events::to_seconds(down) / 10.0, 0.3, 0.15);
  spec->seed = 43;
  EXPECT_NE(events::dos_windows(*spec).front().start + events::dos_windows(*spec).size(),
            w1.front().start + w1.size());
}

TEST(Schedules, PacketLossRatesMatchTheirModels) {
  auto spec = spec_for(4, {{0, 1}, {1, 2}, {2, 3}, {0, 3}}, 200.0);
  spec->packet_loss = {
      events::PacketLossSpec::Kind::bernoulli, 0.2, 0, 0, 0, 1, from_seconds(0.01)};
  struct LossMeter : events::TraceSink {
    double lost_link_slots = 0, slots = 0;
    double last_t = 0;
    std::size_t last_lost = 0;
    void applied(const events::AppliedEvent& e, const events::Context&) override {
      if (e.type != events::EventType::packet_loss) return;
      const double t = events::to_seconds(e.time);
      lost_link_slots += last_lost * (t - last_t) / 0.01;
      last_t = t;
      last_lost = e.links.size();
    }
  };
  auto measure = [&](std::shared_ptr<SimulationSpec> s) {
    events::Simulator sim(s, core::make_dense_propagator());
    auto schedules = events::make_schedules(*s);
    for (auto& x : schedules) sim.add(*x);
    LossMeter m;
    sim.set_trace(&m);
    sim.run();
    m.lost_link_slots += m.last_lost * (200.0 - m.last_t) / 0.01;
    return m.lost_link_slots / (4 * 20000.0);
  };
  EXPECT_NEAR(measure(spec), 0.2, 0.01);
  // Gilbert-Elliott: stationary P(bad) = pgb / (pgb + pbg) = 0.25; loss = 0.25 * 0.8.
  auto ge = std::make_shared<SimulationSpec>(*spec);
  ge->packet_loss = {
      events::PacketLossSpec::Kind::gilbert_elliott, 0, 0.05, 0.15, 0.0, 0.8, from_seconds(0.01)};
  EXPECT_NEAR(measure(ge), 0.2, 0.02);
}

TEST(Schedules, ProximityCrossingIsFoundOnTheClosedFormTrajectory) {
  // Two agents coupled only through proximity: a link appears when they come within
  // the radius. Agent 1 is pushed towards 0 by a constant replace input.
  auto spec = spec_for(2, {}, 4.0);
  spec->topology = {events::TopologySpec::Kind::proximity, {}, {}, {}, 1.0};
  spec->position = {0.0, 3.0};
  spec->attacks = {{1, core::AttackMode::replace, 0, {core::Signal{core::Polynomial{{-0.5}}}}, {}}};
  Outcome r = simulate(spec);
  ASSERT_EQ(r.counts["link_up"], 1);
  double t_up = -1;
  for (const auto& row : r.rec.rows)
    if (row.type == "link_up") t_up = row.t;
  // Until the link appears, agent 0 rests and p1 = 3 - 0.25 t^2: |p1 - p0| = 1 at t = 2 sqrt(2).
  EXPECT_NEAR(t_up, 2 * std::sqrt(2.0), 1e-9);
}

TEST(Loop, FingerprintIsReproducibleAndIndependentOfPropagation) {
  auto spec = spec_for(4, {{0, 1}, {1, 2}, {2, 3}}, 6.0);
  spec->topology.modes.push_back({{0, 2}, {1, 3}});
  spec->topology.dwell = {from_seconds(0.4), from_seconds(0.3)};
  spec->dos.bernoulli = events::DosSpec::Bernoulli{30, 0.4, {}};
  spec->packet_loss = {
      events::PacketLossSpec::Kind::bernoulli, 0.1, 0, 0, 0, 1, from_seconds(0.05)};
  const Outcome a = simulate(spec), b = simulate(spec),
                c = simulate(spec, core::PropagationMethod::sparse);
  EXPECT_EQ(a.fingerprint, b.fingerprint);
  EXPECT_EQ(a.fingerprint, c.fingerprint);
  EXPECT_LT((a.p - c.p).lpNorm<Eigen::Infinity>(), 1e-12);
  EXPECT_EQ(a.fingerprint.size(), 64u);
  spec->seed = 9;
  EXPECT_NE(simulate(spec).fingerprint, a.fingerprint);
}

namespace {

// Reads the recent segments at every one of its samples, `span` back (as the observers'
// crossing_time does one sample period back).
struct LookBack : events::Participant {
  events::Time span = 0, period = 0;
  bool looks = false;  // scheduled as looks (Context::schedule_look), as detectors are
  int samples = 0, segments_seen = 0;
  void start(events::Context& c) override {
    c.keep_segments_for(span);
    next(c, period);
  }
  void next(events::Context& c, events::Time at) {
    if (looks)
      c.schedule_look(at, &LookBack::read, this);
    else
      c.schedule(at, events::Phase::sample, &LookBack::read, this);
  }
  void read(events::Context& c) {
    const auto& r = c.recent_segments();
    ASSERT_FALSE(r.empty());
    EXPECT_EQ(r.back().end, c.now());
    for (std::size_t i = 0; i + 1 < r.size(); ++i) EXPECT_EQ(r[i].end, r[i + 1].start);
    // Everything it reads is there: the segments reach back past now - span...
    EXPECT_TRUE(r.front().start <= c.now() - span || r.front().start == 0)
        << "t " << events::to_seconds(c.now());
    // ...and none that ended before the last step began, span back, is kept (a look's
    // interval is lent, so the ring was last trimmed at the step before it: one more).
    const std::size_t oldest = looks && r.size() > 1 ? 1 : 0;
    EXPECT_GT(r[oldest].end, r.back().start - span) << "t " << events::to_seconds(c.now());
    ++samples;
    segments_seen += static_cast<int>(r.size());
    next(c, c.now() + period);
  }
};

// One look that tries to change the plant.
struct MeddlingLook : events::Participant {
  void start(events::Context& c) override {
    c.schedule_look(from_seconds(0.5), &MeddlingLook::look, this);
  }
  void look(events::Context& c) { c.set_held(0, 1.0); }
};

}  // namespace

TEST(Loop, SegmentsAReaderLooksBackToAreKeptAndOlderOnesRecycled) {
  auto spec = spec_for(4, {{0, 1}, {1, 2}, {2, 3}}, 3.0);
  spec->topology.modes.push_back({{0, 2}, {1, 3}});
  spec->topology.dwell = {from_seconds(0.013), from_seconds(0.007)};  // switches between samples
  events::Simulator sim(spec, core::make_propagator(core::PropagationMethod::sparse));
  auto schedules = events::make_schedules(*spec);
  for (auto& s : schedules) sim.add(*s);
  LookBack reader;
  reader.span = reader.period = from_seconds(0.05);
  sim.add(reader);
  sim.run();
  EXPECT_EQ(reader.samples, 59);
  // About 0.05 / 0.01 segments a sample period: more than one, fewer than the ring.
  EXPECT_GT(reader.segments_seen, 3 * reader.samples);
  EXPECT_LT(reader.segments_seen, 8 * reader.samples);
}

// A look sees the segments of the dynamics up to its instant: the last one runs from the
// last event of the dynamics to the look, and none is missing in between.
TEST(Loop, ALookSeesTheSegmentsUpToItsInstant) {
  for (const double dwell : {0.013, 0.2}) {  // switches between looks, and looks between switches
    auto spec = spec_for(4, {{0, 1}, {1, 2}, {2, 3}}, 3.0);
    spec->topology.modes.push_back({{0, 2}, {1, 3}});
    spec->topology.dwell = {from_seconds(dwell), from_seconds(dwell)};
    events::Simulator sim(spec, core::make_propagator(core::PropagationMethod::sparse));
    auto schedules = events::make_schedules(*spec);
    for (auto& s : schedules) sim.add(*s);
    LookBack reader;
    reader.looks = true;
    reader.span = reader.period = from_seconds(0.05);
    sim.add(reader);
    sim.run();
    EXPECT_EQ(reader.samples, 59);
  }
}

TEST(Loop, ALookThatChangesThePlantIsALogicError) {
  auto spec = spec_for(2, {{0, 1}}, 1.0);
  spec->protocol.sampled = true;
  events::Simulator sim(spec, core::make_propagator(core::PropagationMethod::sparse));
  auto schedules = events::make_schedules(*spec);
  for (auto& s : schedules) sim.add(*s);
  MeddlingLook look;
  sim.add(look);
  EXPECT_THROW(sim.run(), std::logic_error);
}

// A state-dependent event declared through the crossing engine (events/geofence.hpp): a
// lone agent's damped drift p(t) = p0 + v0 (1 - e^{-gamma t}) / gamma leaves the box at
// t* = -ln(1 - gamma (hi - p0) / v0) / gamma, found at the first nanosecond at or after it.
TEST(Geofence, ExitIsTheFirstNanosecondOfTheClosedFormCrossing) {
  for (int d : {1, 2}) {
    auto spec = spec_for(2, {}, 2.0);
    spec->dimension = d;
    // Agent 0 from 0 with velocity 4 (x) [and 0.5 (y), which stays inside]; agent 1 at rest.
    spec->position.assign(2 * d, 0.0);
    spec->velocity.assign(2 * d, 0.0);
    spec->formation.assign(2 * d, 0.0);
    spec->velocity[spec->coordinate(0, 0)] = 4.0;
    if (d == 2) spec->velocity[spec->coordinate(0, 1)] = 0.5;
    events::Simulator sim(spec, core::make_propagator(core::PropagationMethod::sparse));
    auto schedules = events::make_schedules(*spec);
    for (auto& s : schedules) sim.add(*s);
    events::Geofence leaving(0, std::vector<double>(d, -1.0), std::vector<double>(d, 1.0));
    events::Geofence staying(1, std::vector<double>(d, -1.0), std::vector<double>(d, 1.0));
    sim.add(leaving);
    sim.add(staying);
    sim.run();
    const double gamma = spec->protocol.gamma, t_star = -std::log(1 - gamma * 1.0 / 4.0) / gamma;
    ASSERT_TRUE(leaving.exit_time().has_value()) << d;
    EXPECT_EQ(*leaving.exit_time(), static_cast<events::Time>(std::ceil(t_star * 1e9))) << d;
    EXPECT_FALSE(staying.exit_time().has_value());
    EXPECT_EQ(sim.context().event_count(events::EventType::geofence_exit), 1);
  }
}

TEST(Geofence, AnAgentThatStartsOutsideLeavesAtTheStart) {
  auto spec = spec_for(2, {}, 1.0);
  events::Simulator sim(spec, core::make_dense_propagator());
  events::Geofence g(1, {-1.0}, {1.5});  // agent 1 starts at 2
  sim.add(g);
  sim.run();
  EXPECT_EQ(g.exit_time(), events::Time{0});
}
