#pragma once
// One event queue with a documented order of same-time events (docs/model.md, "Events
// at one instant"): by time, then by phase, then by insertion sequence.
//
// Some events only look: a detector's residual test reads the state and changes nothing
// unless it detects. The queue knows them (Event::looks_only) and answers when the next
// event that may change the dynamics is due, so the simulator can keep such instants out
// of the propagation (events/simulator.hpp).
//
// An event is what a participant asked to happen: one of its member functions, called
// with the arguments it scheduled (ns-3's Simulator::Schedule(time, &C::Method, obj,
// args)), so its payload has the types and names the participant gave it.
#include <cstdint>
#include <functional>
#include <optional>
#include <queue>
#include <utility>
#include <vector>

#include "events/time.hpp"

namespace rescue::events {

class Context;

// Same-instant classes, applied in this order.
enum class Phase : std::uint8_t {
  network = 0,    // scheduled network changes (merged into one change)
  attack = 1,     // attack activations and segment changes
  sample = 2,     // detector samples (all of them before any isolation)
  isolation = 3,  // isolations produced by the samples (one more merged change)
  record = 4,     // trace samples: observe only
};

// What an event does when it is due (Context::now() is its time).
using EventAction = std::function<void(Context&)>;

// (owner->*method)(context, args...): a member function and its arguments as an event.
template <class C, class... Params, class... Args>
EventAction make_action(void (C::*method)(Context&, Params...), C* owner, Args&&... args) {
  return [owner, method, ... bound = std::forward<Args>(args)](Context& c) {
    (owner->*method)(c, bound...);
  };
}

struct Event {
  Time time = 0;
  Phase phase = Phase::network;
  std::uint64_t seq = 0;  // insertion order, set by the queue
  EventAction action;
  bool looks_only = false;  // reads the dynamics, changes them only through events it schedules
};

class EventQueue {
 public:
  void push(Event e) {
    e.seq = next_seq_++;
    if (!e.looks_only) changes_.push(e.time);
    heap_.push(std::move(e));
  }
  bool empty() const { return heap_.empty(); }
  const Event& top() const { return heap_.top(); }
  Event pop() {
    Event e = std::move(const_cast<Event&>(heap_.top()));  // popped next: moving out is safe
    heap_.pop();
    // Events leave in time order, so a change that leaves is the earliest change.
    if (!e.looks_only) changes_.pop();
    return e;
  }
  std::size_t size() const { return heap_.size(); }
  // The time of the earliest event that is not looks_only, if any.
  std::optional<Time> next_change() const {
    if (changes_.empty()) return std::nullopt;
    return changes_.top();
  }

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
  // The times of the events that may change the dynamics, earliest on top.
  std::priority_queue<Time, std::vector<Time>, std::greater<>> changes_;
};

}  // namespace rescue::events
