#pragma once
// The detector threshold {"kind": "envelope", "radius": R} or {"kind": "envelope", "box":
// {...}} (docs/reach.md, "The tightest guaranteed threshold"): eps*(t) of each (detector,
// neighbour) at each test instant is the exact maximum of its attack-free residual over
// the ball ||x(0) - center|| <= R, or the box of half-widths around center. It
// is computed here, before the run (the resolution stage, resolution.hpp), from one
// attack-free run that carries the columns of the state-transition map, with observers
// that do not isolate. No x(0) of the set raises a false alarm in the attack-free
// scenario, and a threshold below eps*(t) at any test (beyond the rounding margin below)
// would raise one.
#include "detectors/spec.hpp"
#include "experiments/run/resolution.hpp"

namespace rescue::experiments {

// eps* carries this relative margin over the exact maximum, so that rounding cannot make
// the x(0) that attains it flag.
inline constexpr double kEnvelopeMargin = 1e-9;

// The scenario's detector with the envelope's table filled in.
detectors::DetectorSpec resolve_envelope_threshold(const ResolvedScenario& scenario);

}  // namespace rescue::experiments
