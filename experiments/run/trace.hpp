#pragma once
// Trace outputs: JSON Lines of applied events and CSV state samples (docs/outputs.md).
#include <ostream>

#include "events/simulator.hpp"
#include "experiments/run/run.hpp"

namespace rescue::experiments {

class TraceWriter final : public events::TraceSink {
 public:
  // Any of the three may be null.
  TraceWriter(std::ostream* jsonl, std::ostream* csv, SampleTable* table = nullptr);
  void applied(const events::AppliedEvent& e, const events::Context& c) override;
  void sample(const events::Context& c) override;
  // In R^d (d > 1) a "network" line with the links in use (docs/outputs.md).
  void network_committed(const events::Context& c) override;

 private:
  std::ostream* jsonl_;
  std::ostream* csv_;
  SampleTable* table_;
  bool header_written_ = false;
};

}  // namespace rescue::experiments
