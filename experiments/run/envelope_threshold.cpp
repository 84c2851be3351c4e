#include "experiments/run/envelope_threshold.hpp"

#include <limits>

#include "core/initial_set.hpp"
#include "detectors/observer_parameters.hpp"
#include "experiments/run/assembly.hpp"

namespace rescue::experiments {

detectors::DetectorSpec resolve_envelope_threshold(const ResolvedScenario& resolved) {
  const Scenario& sc = resolved.source();
  const auto& own = resolved.detector.as<detectors::ObserverParameters>();
  const detectors::Threshold& th = own.threshold;
  // The attack-free scenario from the set's center, its observers testing against a
  // threshold they never reach and never isolating: every test is recorded, none acts.
  auto spec = std::make_shared<events::SimulationSpec>(*sc.simulation);
  if (!th.center_position.empty()) {
    spec->position = th.center_position;
    spec->velocity = th.center_velocity;
  }
  auto centred = std::make_shared<Scenario>(sc);
  centred->simulation = spec;
  auto quiet = std::make_shared<detectors::ObserverParameters>(own);
  quiet->isolate = false;
  quiet->threshold = detectors::Threshold{};
  quiet->threshold.value = std::numeric_limits<double>::max();
  ResolvedScenario run = resolved;
  run.scenario = centred;
  run.detector = detectors::DetectorSpec(*resolved.detector.kind, quiet);

  const core::SetGeometry ball(th.set, spec->agents(), spec->dimension);
  AssemblyOptions options;
  options.attacks = false;
  options.shadows = ball.coordinates();
  Assembly a = assemble(run, options);
  auto table = std::make_shared<detectors::EnvelopeTable>();
  table->period = own.sample_period;
  const auto samples = static_cast<std::size_t>(spec->horizon / own.sample_period) + 1;
  a.observers()->set_residual_test_sink([&](const detectors::ResidualTest& t) {
    auto& row = table->by_pair[{t.detector, t.neighbour}];
    if (row.empty()) row.assign(samples, -1.0);  // -1: not tested then
    // The residual of the x(0) that attains the maximum equals it up to rounding, and a
    // test flags |r| > eps: the margin keeps that x(0) itself from flagging.
    row[static_cast<std::size_t>(t.time / own.sample_period)] =
        ball.max(t.axes.data(), t.columns.data()) * (1 + kEnvelopeMargin);
  });
  a.run();
  auto resolved_parameters = std::make_shared<detectors::ObserverParameters>(own);
  resolved_parameters->threshold.envelope = std::move(table);
  return detectors::DetectorSpec(*resolved.detector.kind, std::move(resolved_parameters));
}

}  // namespace rescue::experiments
