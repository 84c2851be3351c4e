#include "events/spec.hpp"

#include "core/random.hpp"

namespace rescue::events {

bool SimulationSpec::malicious(int i) const {
  for (const auto& a : attacks)
    if (a.agent == i) return true;
  return false;
}

std::vector<DosWindow> dos_windows(const SimulationSpec& spec) {
  if (!spec.dos.bernoulli) return spec.dos.windows;
  const auto& b = *spec.dos.bernoulli;
  core::RandomStream rng(spec.seed, {static_cast<std::uint64_t>(core::Stream::dos_trials)});
  std::vector<DosWindow> out;
  auto slot_start = [&](int k) {
    return static_cast<Time>((static_cast<__int128>(spec.horizon) * k) / b.trials);
  };
  for (int k = 0; k < b.trials; ++k) {
    if (!rng.bernoulli(b.p)) continue;
    if (!out.empty() && out.back().end == slot_start(k))
      out.back().end = slot_start(k + 1);
    else
      out.push_back({slot_start(k), slot_start(k + 1), b.links});
  }
  return out;
}

core::EdgeList union_of_modes(const TopologySpec& topology) {
  core::EdgeList all;
  for (const auto& m : topology.modes) all.insert(all.end(), m.begin(), m.end());
  core::normalize(all);
  return all;
}

}  // namespace rescue::events
