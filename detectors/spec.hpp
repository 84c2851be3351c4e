#pragma once
// What the cooperative agents run to defend themselves (docs/model.md, "Local detector"
// and "Baselines"): a kind from the registry (detectors/kinds.hpp) and its parameters.
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/convergence_bounds.hpp"
#include "core/initial_set.hpp"
#include "events/time.hpp"

namespace rescue::detectors {

// The envelope threshold's values: eps*(t) of each (detector, neighbour) at each test
// instant t = k * period, k = 0, 1, ...
struct EnvelopeTable {
  events::Time period = 1;
  std::map<std::pair<int, int>, std::vector<double>> by_pair;
  // std::logic_error for a pair or instant the resolution run did not test.
  double at(int detector, int neighbour, events::Time t) const;
};

struct Threshold {
  enum class Kind {
    constant,     // value
    exponential,  // k exp(-rate (t - t0)) + floor
    theorem,      // eps^{i,j}_sigma of eq. res_threshold, per observer (observers.cpp)
    envelope,     // the largest attack-free residual over a set of x(0), per pair and test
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
  // envelope: the set of x(0) around center, a ball ||x(0) - center|| <= radius or a box of
  // half-widths (velocities fixed with positions_only), center the scenario's x(0) unless
  // given (p and v in the spec's layout), and the table the resolution stage fills
  // (experiments/run/envelope_threshold.hpp).
  core::InitialSet set;
  std::vector<double> center_position, center_velocity;  // empty: the scenario's x(0)
  std::shared_ptr<const EnvelopeTable> envelope;

  // constant and exponential only.
  double at(double t, double t0) const;
};

struct DefenceKind;
struct DefenceParameters;
enum class Measured;

struct DetectorSpec {
  DetectorSpec();  // kind "none"
  DetectorSpec(const DefenceKind& kind, std::shared_ptr<const DefenceParameters> parameters);

  const DefenceKind* kind;                              // never null
  std::shared_ptr<const DefenceParameters> parameters;  // the kind's, never null

  const std::string& name() const;
  // Role and measurements, from the kind's declaration.
  bool observers() const;         // local observers and residual tests (Algorithm 1)
  bool sampled_protocol() const;  // a sampled control law in place of eq. ctrl_proto's
  Measured measured() const;
  // The parameters as the kind's own struct (std::logic_error if they are not).
  template <class P>
  const P& as() const {
    const auto* p = dynamic_cast<const P*>(parameters.get());
    if (!p) throw std::logic_error("detector parameters of another kind than " + name());
    return *p;
  }
};

}  // namespace rescue::detectors
