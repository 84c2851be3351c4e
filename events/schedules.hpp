#pragma once
// The scenario's own processes as participants: topology switching (periodic,
// explicit, proximity with radius-crossing witnesses), DoS windows, packet loss,
// attack activation, and regular state sampling for traces.
#include <map>
#include <memory>
#include <vector>

#include "events/simulator.hpp"

namespace rescue::events {

class TopologySchedule final : public Participant {
 public:
  void start(Context&) override;
  void handle(const Event&, Context&) override;
  std::optional<Witness> witness(Context&, Time t0, Time t1) override;

 private:
  void schedule_next(Context&, Time now, std::size_t index);
  std::size_t mode_index_ = 0;  // periodic: position in the cycle; switches: next switch
};

class DosSchedule final : public Participant {
 public:
  void start(Context&) override;
  void handle(const Event&, Context&) override;

 private:
  std::vector<DosWindow> windows_;
};

class PacketLossSchedule final : public Participant {
 public:
  void start(Context&) override;
  void handle(const Event&, Context&) override;

 private:
  struct Chain {  // Gilbert-Elliott state of one link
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
  void handle(const Event&, Context&) override;

 private:
  core::AttackInput input_at(const Context&, int k, double s) const;
  std::vector<double> captured_position_;  // p~_i(start) of feedback attacks
};

// Calls the trace sink's sample() every `dt` (record phase) and once at the horizon.
class StateSampler final : public Participant {
 public:
  explicit StateSampler(Time dt) : dt_(dt) {}
  void start(Context&) override;
  void handle(const Event&, Context&) override;
  void finish(Context&) override;

 private:
  Time dt_;
};

// The standard schedules of a scenario, in the order they are added to a simulator.
std::vector<std::unique_ptr<Participant>> make_schedules(const SimulationSpec& spec);

}  // namespace rescue::events
