#include "detectors/spec.hpp"

#include <cmath>

namespace rescue::detectors {

double Threshold::at(double t, double t0) const {
  if (kind == Kind::constant) return value;
  return k * std::exp(-rate * (t - t0)) + floor;
}

}  // namespace rescue::detectors
