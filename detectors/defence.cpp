#include "detectors/defence.hpp"

namespace rescue::detectors {

std::unique_ptr<Defence> make_defence(const DetectorSpec& detector, const events::SimulationSpec&) {
  switch (detector.kind) {
    case DetectorSpec::Kind::none:
      return nullptr;
    default:
      return nullptr;
  }
}

}  // namespace rescue::detectors
