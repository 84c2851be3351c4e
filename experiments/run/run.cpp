#include "experiments/run/run.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "core/linalg.hpp"
#include "events/schedules.hpp"
#include "experiments/run/assembly.hpp"
#include "experiments/run/trace.hpp"

namespace rescue::experiments {

// Generated at build time (cmake/git_version.cmake).
extern const char* const kVersion;
extern const char* const kGitCommit;

const char* version() {
  return kVersion;
}
const char* git_commit() {
  return kGitCommit;
}

namespace {

using nlohmann::ordered_json;

// What the defences found and how the adversaries' links ended, into `s`.
void outcome(const Scenario& sc, const events::Context& c,
             const std::vector<detectors::Defence*>& defences, RunSummary& s) {
  const auto& spec = *sc.simulation;
  const int n = spec.agents();
  for (const detectors::Defence* defence : defences) {
    s.detections.insert(s.detections.end(), defence->detections().begin(),
                        defence->detections().end());
    s.isolations.insert(s.isolations.end(), defence->isolations().begin(),
                        defence->isolations().end());
  }
  for (const auto& d : s.detections) s.false_alarms += !spec.malicious(d.suspect);
  const auto& cut = c.network().isolated();
  s.adversary_links_each.assign(s.adversaries.size(), 0);
  for (const auto& e : c.network().ever_base()) {
    const int bad = spec.malicious(e.i) + spec.malicious(e.j);
    s.adversary_links += bad == 1;
    s.cooperative_links += bad == 0;
    if (bad != 1) continue;
    const int a = spec.malicious(e.i) ? e.i : e.j;
    ++s.adversary_links_each[std::lower_bound(s.adversaries.begin(), s.adversaries.end(), a) -
                             s.adversaries.begin()];
  }
  for (int a : s.adversaries) {
    bool exposed = false;
    for (const auto& e : c.network().ever_base()) {
      if (e.i != a && e.j != a) continue;
      const int other = e.i == a ? e.j : e.i;
      if (!spec.malicious(other) && !std::binary_search(cut.begin(), cut.end(), e)) exposed = true;
    }
    if (exposed) s.missed.push_back(a);
  }
  double lo = INFINITY, hi = -INFINITY;
  if (c.dimension() == 1) {
    for (int i = 0; i < n; ++i)
      if (!spec.malicious(i)) {
        lo = std::min(lo, c.position(i));
        hi = std::max(hi, c.position(i));
      }
  } else {  // in R^d: the diameter of the cooperative agents' p - p*
    std::vector<int> coop;
    for (int i = 0; i < n; ++i)
      if (!spec.malicious(i)) coop.push_back(i);
    Eigen::MatrixXd points(coop.size(), c.dimension());
    for (std::size_t k = 0; k < coop.size(); ++k)
      for (int a = 0; a < c.dimension(); ++a) points(k, a) = c.position(coop[k], a);
    lo = 0;
    hi = core::diameter(points);
  }
  s.cooperative_consensus_error = hi >= lo ? hi - lo : 0.0;
  for (const auto& w : events::dos_windows(spec)) {
    if (!w.links.empty() || w.start >= spec.horizon) continue;
    const events::Time end = std::min(w.end, spec.horizon);
    if (!s.dos_windows.empty() && w.start < s.dos_windows.back().second)
      s.dos_windows.back().second = std::max(s.dos_windows.back().second, end);
    else
      s.dos_windows.emplace_back(w.start, end);
  }
}

detectors::ResidualSink residual_writer(std::ostream* out, ResidualTable* table,
                                        std::vector<int> agents) {
  std::sort(agents.begin(), agents.end());
  return [out, table, agents](events::Time t, int i, int j, double r, double eps) {
    if (!agents.empty() && !std::binary_search(agents.begin(), agents.end(), i)) return;
    if (out) {
      char line[160];
      std::snprintf(line, sizeof line, "%.17g,%d,%d,%.17g,%.17g\n", events::to_seconds(t), i, j, r,
                    eps);
      *out << line;
    }
    if (table) {
      table->time.push_back(events::to_seconds(t));
      table->detector.push_back(i);
      table->neighbour.push_back(j);
      table->residual.push_back(r);
      table->threshold.push_back(eps);
    }
  };
}

}  // namespace

void check_output_request(const Scenario& sc, double sample_dt, bool residuals,
                          const std::vector<int>& residual_agents,
                          const OutputArgumentNames& names) {
  if (sample_dt != 0) {
    if (!(sample_dt > 0))
      throw core::InputError(names.source, names.sample_dt,
                             "expected a positive sampling interval in seconds");
    if (const char* problem = events::off_grid(sample_dt))
      throw core::InputError(names.source, names.sample_dt, problem);
    const events::Time step = events::from_seconds(sample_dt);
    if (step < 1)  // 1e-300 s is on the grid, as 0 ns: no interval at all
      throw core::InputError(names.source, names.sample_dt,
                             "expected a sampling interval of at least 1e-09 s (one nanosecond)");
    const double rows = static_cast<double>(sc.simulation->horizon) / static_cast<double>(step);
    if (rows > kMaxSampleRows)
      throw core::InputError(names.source, names.sample_dt,
                             "would write " + std::to_string(static_cast<long long>(rows)) +
                                 " sample rows over the horizon, more than the limit of " +
                                 std::to_string(static_cast<long long>(kMaxSampleRows)) +
                                 "; choose a larger interval");
  }
  if (!residuals) return;
  if (!sc.detector.observers())
    throw core::InputError(sc.file, "detector.kind",
                           names.residuals + " needs an observer detector (two_hop or one_hop)");
  for (int i : residual_agents)
    if (i < 0 || i >= sc.simulation->agents())
      throw core::InputError(
          names.source, names.residual_agents,
          "expected agent ids in 0.." + std::to_string(sc.simulation->agents() - 1));
}

nlohmann::ordered_json run_scenario(const Scenario& sc, const RunOptions& options) {
  return summary_json(run(resolve(sc), options));
}

nlohmann::ordered_json run_scenario(const ResolvedScenario& resolved, const RunOptions& options) {
  return summary_json(run(resolved, options));
}

RunSummary run(const ResolvedScenario& resolved, const RunOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  const Scenario& sc = resolved.source();
  const auto& spec = *sc.simulation;
  AssemblyOptions assembly;
  assembly.propagation = options.propagation;
  assembly.execution = options.execution;
  assembly.external = options.external;
  Assembly a = assemble(resolved, assembly);
  const bool sampled = options.samples || options.sample_table;
  TraceWriter writer(options.trace, options.samples, options.sample_table);
  std::unique_ptr<events::StateSampler> sampler;
  if (sampled && options.sample_dt > 0) {
    sampler = std::make_unique<events::StateSampler>(options.sample_dt);
    a.add(*sampler);
  }
  if (options.trace || sampled) a.simulator().set_trace(&writer);
  if (auto* observers = a.observers(); observers && (options.residuals || options.residual_table)) {
    if (options.residuals) *options.residuals << "t,detector,neighbour,residual,threshold\n";
    observers->set_residual_sink(
        residual_writer(options.residuals, options.residual_table, options.residual_agents));
  }
  if (options.interruption_point) a.simulator().set_interruption_point(options.interruption_point);
  a.run();

  const events::Context& c = a.context();
  RunSummary s;
  s.scenario = sc.name;
  s.horizon = events::to_seconds(spec.horizon);
  s.agents = spec.agents();
  s.dimension = spec.dimension;
  // The detector's name, and the external control law's: an external participant is named
  // by its own name, and a scenario's protocol kind an external protocol replaced is gone.
  const auto& external = options.external;
  s.detector = external.detector                                     ? external.detector_name
               : external.protocol && sc.detector.sampled_protocol() ? "none"
                                                                     : sc.detector.name();
  s.protocol = external.protocol_name;
  s.detects = external.detector || sc.detector.observers();
  s.adversaries = sc.adversaries();
  for (int i = 0; i < s.agents; ++i)
    for (int ax = 0; ax < spec.dimension; ++ax) {
      s.final_position.push_back(c.position(i, ax) + spec.formation[spec.coordinate(i, ax)]);
      s.final_velocity.push_back(c.velocity(i, ax));
    }
  outcome(sc, c, a.defences(), s);
  s.events = c.event_counts();
  s.total_events = c.total_events();
  s.fingerprint = c.fingerprint();
  s.propagation = std::string(a.simulator().propagator().name());
  s.provenance = {version(), git_commit(), sc.sha256};
  s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return s;
}

}  // namespace rescue::experiments
