#include "experiments/run/assembly.hpp"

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

}  // namespace

detectors::ObserverDefence* Assembly::observers() const {
  return dynamic_cast<detectors::ObserverDefence*>(defence_.get());
}

void Assembly::run() {
  translating_input_errors(file_, [&] { simulator_->run(); });
}

Assembly assemble(const Scenario& scenario, const AssemblyOptions& options) {
  Assembly a;
  a.file_ = scenario.file;
  if (options.attacks) {
    a.spec_ = scenario.simulation;
  } else {
    auto spec = std::make_shared<events::SimulationSpec>(*scenario.simulation);
    spec->attacks.clear();
    a.spec_ = std::move(spec);
  }
  translating_input_errors(a.file_, [&] {
    a.simulator_ =
        std::make_unique<events::Simulator>(a.spec_, core::make_propagator(options.propagation));
    a.schedules_ = events::make_schedules(*a.spec_);
    for (auto& s : a.schedules_) a.simulator_->add(*s);
    if (options.defence) a.defence_ = detectors::make_defence(scenario.detector, *a.spec_);
    if (a.defence_) a.simulator_->add(*a.defence_);
  });
  return a;
}

}  // namespace rescue::experiments
