#include "experiments/run/assembly.hpp"

#include <stdexcept>

#include "core/input_error.hpp"
#include "events/schedules.hpp"

namespace rescue::experiments {
namespace {

// The input errors that only show once the model is built or run, as the InputError
// that names where the scenario set them.
template <class F>
void translating_input_errors(const std::string& file, F&& f) {
  try {
    f();
  } catch (const detectors::GainError& e) {
    throw core::InputError(file, "detector.hv", e.what());
  }
}

// --propagation dense forms the joint matrix of every configuration: a scenario whose
// largest mode would pass core::kMaxDenseStates (agents' states and their observers')
// is refused here, before the run. Attack signals' few states and proximity graphs,
// which form during the run, are left to the propagator's own check.
void refuse_dense_beyond_limit(const Scenario& scenario, const events::SimulationSpec& spec,
                               const AssemblyOptions& options) {
  if (options.propagation != core::PropagationMethod::dense) return;
  const long long agents = (spec.protocol.sampled ? 3 : 2) * static_cast<long long>(spec.agents());
  const auto& modes = spec.topology.modes;
  for (std::size_t m = 0; m < modes.size(); ++m) {
    const long long states =
        agents +
        (options.defence ? detectors::observer_states(scenario.detector, spec, modes[m]) : 0);
    if (states > core::kMaxDenseStates)
      throw core::InputError(core::kCommandLine, "--propagation dense",
                             "mode " + std::to_string(m) + " of " + scenario.file +
                                 " makes a joint system of " + std::to_string(states) +
                                 " states (agents and observers), more than the dense "
                                 "method's limit of " +
                                 std::to_string(core::kMaxDenseStates) +
                                 "; use --propagation auto, sparse or cascade");
  }
}

}  // namespace

detectors::ObserverDefence* Assembly::observers() const {
  return dynamic_cast<detectors::ObserverDefence*>(own_.get());
}

std::vector<detectors::Defence*> Assembly::defences() const {
  // The scenario's own is a control law only when no external one replaced it, and a
  // detector only when no external one did: either way this is law first, detector next.
  std::vector<detectors::Defence*> out;
  for (const auto* d : {&external_protocol_, &own_, &external_detector_})
    if (*d) out.push_back(d->get());
  return out;
}

void Assembly::run() {
  translating_input_errors(file_, [&] { simulator_->run(); });
}

Assembly assemble(const ResolvedScenario& resolved, const AssemblyOptions& options) {
  if (options.defence && !resolved.defence_resolved)
    throw std::logic_error("assemble: a scenario resolved without its defence, with defence on");
  const Scenario& scenario = resolved.source();
  Assembly a;
  a.scenario_ = resolved.scenario;
  a.file_ = scenario.file;
  const ExternalDefences& external = options.external;
  if (options.attacks && !(options.defence && external.protocol) && options.shadows.empty()) {
    a.spec_ = scenario.simulation;
  } else {
    auto spec = std::make_shared<events::SimulationSpec>(*scenario.simulation);
    if (!options.attacks) spec->attacks.clear();
    // An external control law is sampled with zero-order hold: the plant holds inputs.
    if (options.defence && external.protocol) spec->protocol.sampled = true;
    spec->shadows = options.shadows;
    a.spec_ = std::move(spec);
  }
  refuse_dense_beyond_limit(scenario, *a.spec_, options);
  translating_input_errors(a.file_, [&] {
    a.simulator_ = std::make_unique<events::Simulator>(
        a.spec_, core::make_propagator(options.propagation, options.execution), options.execution);
    a.schedules_ = events::make_schedules(*a.spec_);
    for (auto& s : a.schedules_) a.simulator_->add(*s);
    if (options.defence) {
      // The scenario's defence, unless an external one takes its role.
      const bool replaced =
          resolved.detector.sampled_protocol() ? bool(external.protocol) : bool(external.detector);
      if (!replaced) a.own_ = detectors::make_defence(resolved.detector, *a.spec_);
      if (external.protocol) a.external_protocol_ = external.protocol(*a.spec_, resolved.detector);
      if (external.detector) a.external_detector_ = external.detector(*a.spec_, resolved.detector);
    }
    for (detectors::Defence* d : a.defences()) a.simulator_->add(*d);
  });
  return a;
}

}  // namespace rescue::experiments
