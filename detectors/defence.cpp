#include "detectors/defence.hpp"

#include "detectors/dp_msr.hpp"
#include "detectors/observers.hpp"

namespace rescue::detectors {

std::unique_ptr<Defence> make_defence(const DetectorSpec& detector,
                                      const events::SimulationSpec& spec) {
  switch (detector.kind) {
    case DetectorSpec::Kind::two_hop:
    case DetectorSpec::Kind::one_hop:
      return std::make_unique<ObserverDefence>(detector, spec);
    case DetectorSpec::Kind::dp_msr:
      return std::make_unique<DpMsrDefence>(detector);
    case DetectorSpec::Kind::none:
      break;
  }
  return nullptr;
}

}  // namespace rescue::detectors
