#pragma once
// The scenario's own processes as participants: topology switching (periodic,
// explicit, proximity with radius-crossing witnesses), DoS windows, packet loss,
// attack activation, and regular state sampling for traces.
#include <map>
#include <memory>
#include <vector>

#include "events/proximity.hpp"
#include "events/simulator.hpp"

namespace rescue::events {

class TopologySchedule final : public Participant {
 public:
  void start(Context&) override;
  std::optional<Witness> witness(Context&, Time t1) override;

 private:
  /// @name Events
  //@{
  void switch_mode(Context&);                                // the next mode of the schedule
  void toggle_links(Context&, const core::EdgeList& links);  // proximity crossings
  //@}
  void schedule_next(Context&, Time now, std::size_t index);
  std::size_t mode_index_ = 0;  // periodic: position in the cycle; switches: next switch
  ProximityMemo proximity_;     // proximity: the model's balanced log norm
};

class DosSchedule final : public Participant {
 public:
  void start(Context&) override;

 private:
  /// @name Events
  //@{
  void window_start(Context&, int window);
  void window_end(Context&, int window);
  //@}
  std::vector<DosWindow> windows_;
};

class PacketLossSchedule final : public Participant {
 public:
  void start(Context&) override;

 private:
  void slot_begins(Context&);  // event: draws every link's loss for the slot that begins
  struct Chain {               // Gilbert-Elliott state of one link
    bool bad = false;
    std::int64_t slot = -1;  // last slot drawn
  };
  bool lost_in_slot(const Context&, core::Edge e, std::int64_t slot);
  std::map<core::Edge, Chain> chains_;
  core::EdgeList lost_;
};

class AttackSchedule final : public Participant {
 public:
  void start(Context&) override;

 private:
  /// @name Events
  //@{
  void activate(Context&, int attack);      // at the attack's start
  void next_segment(Context&, int attack);  // at a breakpoint of its signal
  //@}
  core::AttackInput input_at(const Context&, int k, double s) const;
  core::Exosystem axis_exosystem(const AttackLaw& law, double anchor, double s) const;
  void add_shadow_anchors(const Context& c, core::AttackInput& in, int k, const AttackLaw& law,
                          int at, double s) const;
  std::vector<std::vector<double>> captured_position_;  // p~_i(start) per state axis (feedback)
};

// Calls the trace sink's sample() every `dt` (record phase) and once at the horizon.
class StateSampler final : public Participant {
 public:
  explicit StateSampler(Time dt) : dt_(dt) {}
  void start(Context&) override;
  void finish(Context&) override;

 private:
  void sample(Context&);  // event
  Time dt_;
};

// The standard schedules of a scenario, in the order they are added to a simulator.
std::vector<std::unique_ptr<Participant>> make_schedules(const SimulationSpec& spec);

}  // namespace rescue::events
