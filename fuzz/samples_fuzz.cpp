// The attack samples CSV reader: experiments::parse_samples_csv, what a "samples" signal
// reads. What it accepts must keep its contract: at least one row, times >= 0 on the
// nanosecond grid and strictly increasing there, finite values within 1e12.
#include <cmath>

#include "events/time.hpp"
#include "experiments/scenario/scenario.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rescue;
  return fuzz::accept_or_input_error([&] {
    const core::Samples s = experiments::parse_samples_csv(fuzz::text(data, size), "fuzz.csv");
    if (s.times.empty() || s.times.size() != s.values.size())
      fuzz::bug("accepted samples without rows, or times and values of different counts", "");
    events::Time previous = -1;
    for (std::size_t k = 0; k < s.times.size(); ++k) {
      if (!(s.times[k] >= 0) || events::off_grid(s.times[k]))
        fuzz::bug("accepted a time off the nanosecond grid", std::to_string(s.times[k]));
      if (!std::isfinite(s.values[k]) || std::abs(s.values[k]) > 1e12)
        fuzz::bug("accepted a value beyond the magnitude limit", std::to_string(s.values[k]));
      const events::Time ns = events::from_seconds(s.times[k]);
      if (ns <= previous)
        fuzz::bug("accepted times not increasing on the grid", std::to_string(ns));
      previous = ns;
    }
  });
}
