#pragma once
// The one place a scenario becomes a simulator ready to run: the plant, the scenario's
// schedules (topology, DoS, packet loss, attacks) and its defence, added in that order.
// It takes the ResolvedScenario of the resolution stage (resolution.hpp), so assembling
// never runs a simulation.
// Every command that simulates a scenario (`rescue run`, `rescue check`, `rescue graph
// pe`, campaigns) assembles it here, so they all run the same model and report the same
// input errors: an error the input caused surfaces as core::InputError (exit status 2)
// naming the scenario file and the key, whichever command hit it.
//
// Configuration reaches the assembly through AssemblyOptions alone (a plain struct):
//
//   auto a = assemble(resolve(scenario), {.attacks = false});   // the attack-free twin
//   a.add(recorder);                                  // sees the defence's changes first
//   a.run();
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/propagator.hpp"
#include "detectors/defence.hpp"
#include "detectors/observers.hpp"
#include "events/simulator.hpp"
#include "experiments/run/resolution.hpp"

namespace rescue::experiments {

// Participants a caller brings in place of the scenario's own (the Python package's
// rescue.Protocol and rescue.Detector). Each factory makes a fresh one for every run.
struct ExternalDefences {
  // The run's spec and the scenario's own defence (its measurement noise, for instance).
  using Factory = std::function<std::unique_ptr<detectors::Defence>(
      const events::SimulationSpec&, const detectors::DetectorSpec&)>;
  // A sampled control law in place of the scenario's (a protocol kind such as dp_msr is
  // replaced; the run then uses the sampled plant, as those kinds do).
  Factory protocol;
  std::string protocol_name;  // for the summary: "python:ClassName"
  // A detector in place of the scenario's observers (or alongside its protocol kind).
  Factory detector;
  std::string detector_name;
  bool any() const { return protocol || detector; }
};

struct AssemblyOptions {
  core::PropagationMethod propagation = core::PropagationMethod::automatic;
  core::ExecutionSettings execution;  // threads of this run (never what it computes)
  bool attacks = true;  // false: the scenario with its attacks removed (everyone cooperates)
  bool defence = true;  // false: no defence at all (neither the scenario's nor `external`)
  ExternalDefences external;
  // Columns of the state-transition map propagated with the run (events::SimulationSpec::
  // shadows; experiments/reach).
  std::vector<int> shadows;
};

class Assembly {
 public:
  /// @name What was assembled
  //@{
  events::Simulator& simulator() { return *simulator_; }
  const events::Context& context() const { return simulator_->context(); }
  const events::SimulationSpec& spec() const { return *spec_; }
  // The defences that run, in order: the control law (the scenario's protocol kind, or
  // the external protocol), then the detector (the scenario's observers, or the external
  // one). Empty for kind "none" or when the options left them out.
  std::vector<detectors::Defence*> defences() const;
  // The scenario's own defence when it runs (null when none runs or it was replaced).
  detectors::Defence* defence() const { return own_.get(); }
  // The scenario's observers (two_hop, one_hop) when they run, else null.
  detectors::ObserverDefence* observers() const;
  //@}

  /// @name Running
  //@{
  // Adds a participant after the schedules and the defence: at every instant it sees
  // the network change, the observers' new models and their resets after they do.
  void add(events::Participant& participant) { simulator_->add(participant); }
  // Runs [0, horizon). Throws core::InputError for what the input caused (an observer
  // gain that is not Hurwitz: detector.hv) and events::NumericalError when the
  // trajectory goes non-finite (the run failed; exit status 1).
  void run();
  //@}

 private:
  friend Assembly assemble(const ResolvedScenario&, const AssemblyOptions&);
  Assembly() = default;
  std::string file_;                          // the scenario file, for errors
  std::shared_ptr<const Scenario> scenario_;  // kept alive for the run
  std::shared_ptr<const events::SimulationSpec> spec_;
  std::vector<std::unique_ptr<events::Participant>> schedules_;
  std::unique_ptr<detectors::Defence> own_;  // the scenario's (when it runs)
  std::unique_ptr<detectors::Defence> external_protocol_, external_detector_;
  std::unique_ptr<events::Simulator> simulator_;
};

// A scenario resolved without its defence (without_defence) assembles only with
// `defence = false` (std::logic_error otherwise).
Assembly assemble(const ResolvedScenario& scenario, const AssemblyOptions& options = {});

}  // namespace rescue::experiments
