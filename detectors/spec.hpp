#pragma once
// What the cooperative agents run to defend themselves (docs/model.md,
// "Local detector" and "Baselines").
#include "core/convergence_bounds.hpp"
#include "events/time.hpp"

namespace rescue::detectors {

struct Threshold {
  enum class Kind {
    constant,     // value
    exponential,  // k exp(-rate (t - t0)) + floor
    theorem,      // eps^{i,j}_sigma of eq. res_threshold, per observer (observers.cpp)
  };
  enum class Since { start, reset };  // t0 of the exponential: run start or last re-initialisation
  Kind kind = Kind::constant;
  double value = 0.95;                // constant
  double k = 0, rate = 0, floor = 0;  // exponential
  Since since = Since::start;
  // theorem: the PE window T (0: the default of experiments/run/theorem_threshold.hpp), and
  // the state bound of prop:convergence_PE_like, set there before the run.
  double window = 0;
  core::StateBound state;

  // constant and exponential only.
  double at(double t, double t0) const;
};

struct DetectorSpec {
  enum class Kind { none, two_hop, one_hop, dp_msr };
  Kind kind = Kind::none;
  // Observers (two_hop, one_hop).
  double hv = 2.0;
  events::Time sample_period = 10'000'000;  // 0.01 s
  Threshold threshold;
  bool isolate = true;
  double noise_std = 0;  // Gaussian noise on the sampled measurement
  // DP-MSR baseline.
  int F = 1;
  events::Time period = 10'000'000;

  bool observers() const { return kind == Kind::two_hop || kind == Kind::one_hop; }
};

}  // namespace rescue::detectors
