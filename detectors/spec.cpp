#include "detectors/spec.hpp"

#include <stdexcept>

#include <cmath>

#include "detectors/kinds.hpp"

namespace rescue::detectors {

double Threshold::at(double t, double t0) const {
  if (kind == Kind::constant) return value;
  return k * std::exp(-rate * (t - t0)) + floor;
}

double EnvelopeTable::at(int detector, int neighbour, events::Time t) const {
  const auto it = by_pair.find({detector, neighbour});
  const auto k = static_cast<std::size_t>(t / period);
  if (it == by_pair.end() || k >= it->second.size() || !(it->second[k] >= 0))
    throw std::logic_error("envelope threshold: the attack-free run did not test " +
                           std::to_string(detector) + "-" + std::to_string(neighbour) +
                           " at t = " + std::to_string(events::to_seconds(t)));
  return it->second[k];
}

DetectorSpec::DetectorSpec() : kind(find_defence_kind("none")), parameters(kind->defaults()) {}

DetectorSpec::DetectorSpec(const DefenceKind& k, std::shared_ptr<const DefenceParameters> p)
    : kind(&k), parameters(std::move(p)) {}

const std::string& DetectorSpec::name() const {
  return kind->name;
}
bool DetectorSpec::observers() const {
  return kind->role == DefenceRole::observers;
}
bool DetectorSpec::sampled_protocol() const {
  return kind->role == DefenceRole::protocol;
}
Measured DetectorSpec::measured() const {
  return kind->measured;
}

}  // namespace rescue::detectors
