#pragma once
// One event queue with a documented order of same-time events (DESIGN.md section 2):
// by time, then by phase, then by insertion sequence.
#include <cstdint>
#include <queue>
#include <vector>

#include "events/time.hpp"

namespace rescue::events {

class Participant;

// Same-instant classes, applied in this order.
enum class Phase : std::uint8_t {
  network = 0,    // scheduled network changes (merged into one change)
  attack = 1,     // attack activations and segment changes
  sample = 2,     // detector samples (all of them before any isolation)
  isolation = 3,  // isolations produced by the samples (one more merged change)
  record = 4,     // trace samples: observe only
};

struct Event {
  Time time = 0;
  Phase phase = Phase::network;
  std::uint64_t seq = 0;
  Participant* owner = nullptr;
  std::int64_t tag = 0;  // owner-defined
  int a = -1, b = -1;    // owner-defined (agents, link ends)
};

class EventQueue {
 public:
  void push(Event e) {
    e.seq = next_seq_++;
    heap_.push(e);
  }
  bool empty() const { return heap_.empty(); }
  const Event& top() const { return heap_.top(); }
  Event pop() {
    Event e = heap_.top();
    heap_.pop();
    return e;
  }
  std::size_t size() const { return heap_.size(); }

 private:
  struct Later {
    bool operator()(const Event& x, const Event& y) const {
      if (x.time != y.time) return x.time > y.time;
      if (x.phase != y.phase) return x.phase > y.phase;
      return x.seq > y.seq;
    }
  };
  std::priority_queue<Event, std::vector<Event>, Later> heap_;
  std::uint64_t next_seq_ = 0;
};

}  // namespace rescue::events
