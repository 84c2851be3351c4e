#include "experiments/run/resolution.hpp"

#include <stdexcept>

#include "experiments/run/envelope_threshold.hpp"
#include "experiments/run/switching.hpp"
#include "experiments/run/theorem_threshold.hpp"

namespace rescue::experiments {

ResolvedScenario without_defence(const Scenario& scenario) {
  ResolvedScenario r;
  r.scenario = std::make_shared<const Scenario>(scenario);
  r.detector = scenario.detector;
  r.pe_window = default_pe_window(scenario);
  r.defence_resolved = false;
  return r;
}

ResolvedScenario resolve(std::shared_ptr<const Scenario> scenario, const ResolveOptions& options) {
  ResolvedScenario r;
  r.scenario = std::move(scenario);
  const Scenario& sc = *r.scenario;
  r.detector = sc.detector;
  const auto* observers =
      sc.detector.observers() ? &sc.detector.as<detectors::ObserverParameters>() : nullptr;
  const bool theorem =
      observers && observers->threshold.kind == detectors::Threshold::Kind::theorem;
  r.pe_window = theorem && observers->threshold.window > 0 ? observers->threshold.window
                                                           : default_pe_window(sc);
  if (theorem || options.attack_free_links) {
    ResolvedScenario links = r;
    links.defence_resolved = false;
    r.attack_free_links = switching_signal(links, /*with_defence=*/false, /*attacks=*/false);
  }
  if (theorem)
    r.detector = resolve_theorem_threshold(sc, attack_free_mu(r, r.pe_window), r.pe_window);
  if (observers && observers->threshold.kind == detectors::Threshold::Kind::envelope)
    r.detector = resolve_envelope_threshold(r);
  return r;
}

ResolvedScenario resolve(const Scenario& scenario, const ResolveOptions& options) {
  return resolve(std::make_shared<const Scenario>(scenario), options);
}

double attack_free_mu(const ResolvedScenario& r, double window) {
  if (!r.attack_free_links)
    throw std::logic_error("attack_free_mu: the scenario was resolved without its links");
  return graph::pe_mu(graph::SwitchingSignal(r.spec().agents(), *r.attack_free_links,
                                             events::to_seconds(r.spec().horizon)),
                      window)
      .mu;
}

}  // namespace rescue::experiments
