#include "detectors/sampled_detector.hpp"

#include <algorithm>
#include <cstdio>

#include "core/input_error.hpp"

namespace rescue::detectors {

void SampledDetector::start(events::Context& c) {
  c.schedule_look(0, &SampledDetector::sample, this);
}

void SampledDetector::sample(events::Context& c) {
  const events::Time t = c.now();
  std::vector<std::pair<int, int>> flagged;
  for (int i = 0; i < c.spec().agents(); ++i) {
    if (c.spec().malicious(i)) continue;
    const std::vector<int>& neighbours = c.network().neighbours(i);
    std::vector<int> ids = flags(c, i, neighbours);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    for (int j : ids) {
      if (!std::binary_search(neighbours.begin(), neighbours.end(), j)) {
        std::string linked;
        for (int k : neighbours) linked += (linked.empty() ? "" : ", ") + std::to_string(k);
        char instant[96];
        std::snprintf(instant, sizeof instant, "t = %.9g s, agent %d", events::to_seconds(t), i);
        throw core::InputError(caller(), instant,
                               "flagged " + std::to_string(j) +
                                   ", which is not a neighbour of agent " + std::to_string(i) +
                                   " now (neighbours: " + (linked.empty() ? "none" : linked) + ")");
      }
      if (detected_.insert({i, j}).second) {
        detections_.push_back({t, events::to_seconds(t), i, j});
        flagged.emplace_back(i, j);
      }
    }
  }
  c.record({.time = t, .type = events::EventType::detector_sample});
  for (auto [i, j] : flagged) {
    c.record({.time = t, .type = events::EventType::detection, .agents = {i, j}});
    if (isolate_) c.schedule(t, events::Phase::isolation, &SampledDetector::isolate, this, i, j);
  }
  c.schedule_look(t + period_, &SampledDetector::sample, this);
}

void SampledDetector::isolate(events::Context& c, int detector, int suspect) {
  cuts_.cut(c, detector, suspect, isolations_);
}

}  // namespace rescue::detectors
