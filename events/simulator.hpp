#pragma once
// The simulator loop and a run's mutable state (Drake's Simulator / Context split):
// the SimulationSpec is immutable; everything that changes lives in a Context.
//
//   loop { next event of the dynamics (or an earlier witness crossing); the looks due
//          before it (residual tests, Context::schedule_look), each on a chain of their
//          own, the next event moving up to a look's instant if it schedules a change
//          there; read out (record phase) every instant before it from the present state,
//          without starting a segment; advance plant and driven blocks in closed form to
//          it; apply that instant's events in phase order, committing network changes
//          once per phase }
//
// Readouts (Phase::record) are therefore outside the dynamics: a run applies the same
// events at the same nanoseconds and reaches the same state, bit for bit, whatever it
// records. Looks are outside them too until one detects: the state at every event of the
// dynamics is propagated from the previous one, however often a detector tests.
#include <algorithm>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/cascade.hpp"
#include "core/parallel.hpp"
#include "core/plant.hpp"
#include "core/propagator.hpp"
#include "core/random.hpp"
#include "events/event_queue.hpp"
#include "events/event_types.hpp"
#include "events/network.hpp"
#include "events/spec.hpp"

namespace rescue::events {

class Context;

// What an applied event changed, for the trace and the fingerprint. Built with named
// fields: c.record({.time = t, .type = EventType::isolation, .agents = {i, j}, .links =
// {link}}). `agents`, `links` and `ids` enter the run's fingerprint; `values` (floating
// point) only the trace.
struct AppliedEvent {
  Time time = 0;
  EventType type = EventType::topology;
  std::vector<int> agents{};
  core::EdgeList links{};
  std::vector<std::pair<std::string, std::int64_t>> ids{};
  std::vector<std::pair<std::string, double>> values{};
};

// Something that takes part in a run: a schedule, a detector, a recorder. It schedules
// its own events (Context::schedule, with the member function each calls) and is told
// of the run's milestones.
class Participant {
 public:
  virtual ~Participant() = default;
  virtual void start(Context&) {}            // t = 0, before any event
  virtual void network_changed(Context&) {}  // after each committed change
  virtual void finish(Context&) {}           // at the horizon

  // A crossing that must become an event: the first instant in (now, t1] at which one
  // of its witness functions changes sign on the closed-form trajectory from the
  // present state, and what to do then (applied in the network phase of that instant).
  // It must be a function of the dynamics alone: t1 is the next event of the dynamics,
  // never a readout.
  struct Witness {
    Time time;
    EventAction action;
  };
  virtual std::optional<Witness> witness(Context&, Time /*t1*/) { return {}; }
};

class TraceSink {
 public:
  virtual ~TraceSink() = default;
  virtual void applied(const AppliedEvent&, const Context&) {}
  virtual void sample(const Context&) {}  // the state on a regular grid
  // After each committed network change (the links in use now); not an applied event.
  virtual void network_committed(const Context&) {}
};

// A propagated interval, kept so detectors can root-find inside it.
struct Segment {
  Time start = 0, end = 0;
  std::shared_ptr<const core::CascadeModel> model;  // shared: a segment per step copies no blocks
  std::vector<core::CascadeState> axes;             // at `start`, one state per axis
};

// A run failed numerically (non-finite state): stops the run, names time and event.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Context {
 public:
  explicit Context(std::shared_ptr<const SimulationSpec> spec,
                   core::ExecutionSettings execution = {});

  Time now() const { return now_; }
  const SimulationSpec& spec() const { return *spec_; }
  // How this run spreads its work over threads (never what it computes).
  const core::ExecutionSettings& execution() const { return execution_; }

  // Calls (owner->*method)(*this, args...) at `time`, in `phase` (ns-3's
  // Simulator::Schedule): the event's payload is the method's own typed arguments.
  // Phase::record events are readouts: they see the state at their time, computed from
  // the present one, and may schedule only further readouts.
  template <class C, class... Params, class... Args>
  void schedule(Time time, Phase phase, void (C::*method)(Context&, Params...), C* owner,
                Args&&... args) {
    schedule(time, phase, make_action(method, owner, std::forward<Args>(args)...));
  }
  void schedule(Time time, Phase phase, EventAction action);
  // The same in Phase::sample for an event that only looks (a residual test). At an
  // instant with nothing else due it sees the state there, from a chain of its own, and
  // the instant starts no propagated interval: the dynamics' events and states do not
  // depend on how often it looks. It changes the run only through the events it
  // schedules; one for its own instant (an isolation) makes that instant an event of the
  // dynamics. While it runs, the setters below throw std::logic_error.
  template <class C, class... Params, class... Args>
  void schedule_look(Time time, void (C::*method)(Context&, Params...), C* owner, Args&&... args) {
    schedule(time, Phase::sample, make_action(method, owner, std::forward<Args>(args)...), true);
  }
  void record(AppliedEvent event);

  NetworkState& network() { return network_; }
  const NetworkState& network() const { return network_; }

  /// @name Plant state, one copy per axis (p~ = p - p*, v, held inputs, exosystem states)
  /// Every axis follows the same model (the team's system is the Kronecker product with
  /// I_d), so an axis is one more right-hand side of the same propagation.
  //@{
  int dimension() const { return spec_->dimension; }
  // The state's copies: the dimension() axes, then one per shadow column (spec().shadows).
  // A shadow follows the same model with no forcing, so a participant that writes the
  // state (an observer's reset, a held input) writes every copy by the same linear map;
  // decisions read the first dimension() only.
  int state_axes() const { return static_cast<int>(state_.size()); }
  const core::PlantLayout& layout() const { return layout_; }
  double position(int i, int axis = 0) const { return state_[axis].plant[layout_.position(i)]; }
  double velocity(int i, int axis = 0) const { return state_[axis].plant[layout_.velocity(i)]; }
  void set_held(int i, double u, int axis = 0) {
    refuse_while_looking("set_held");
    state_[axis].plant[layout_.held(i)] = u;
  }
  // Activates (or replaces) attack slot k; axis a's exosystem starts at input.initial(a).
  void set_attack(int k, core::AttackInput input);
  const core::AttackInput* attack(int k) const;
  //@}

  /// @name Driven blocks (observers): a slot per block, its model and a state per axis
  //@{
  int add_block();
  void set_block(int id, std::shared_ptr<const core::DrivenBlock> model,
                 std::vector<Eigen::VectorXd> axis_states);
  void set_block_model(int id, std::shared_ptr<const core::DrivenBlock> model);  // keeps state
  const Eigen::VectorXd& block_state(int id, int axis = 0) const { return state_[axis].blocks[id]; }
  const core::DrivenBlock* block_model(int id) const { return blocks_[id].get(); }
  //@}

  // The model now (assembled when something changed) and the revision that names it.
  const core::CascadeModel& model();
  std::uint64_t revision() const { return revision_; }
  const core::CascadeState& state(int axis = 0) const { return state_[axis]; }
  // The most recent propagated intervals, oldest first: every one that ends less than
  // the longest keep_segments_for span before the present, or, until a reader says
  // so, the last kRecentSegments.
  static constexpr std::size_t kRecentSegments = 8;
  const std::deque<Segment>& recent_segments() const { return recent_; }
  // A reader of recent_segments() says it reads segments that end less than `span`
  // before the present: they are all kept, and older ones are recycled first, so the
  // buffers a step writes are ones it wrote a moment ago, still in cache (a 1,000-agent
  // team's state is 0.3 MB; eight of them are not).
  void keep_segments_for(Time span) { lookback_ = std::max(lookback_, span); }
  const Segment& last_segment() const { return recent_.back(); }

  // How many events of each type the run applied so far.
  const std::array<std::int64_t, kEventTypes>& event_counts() const { return counts_; }
  std::int64_t event_count(EventType type) const { return counts_[static_cast<std::size_t>(type)]; }
  std::int64_t total_events() const { return total_events_; }
  std::string fingerprint() const;  // SHA-256 hex of the applied event sequence
  // The type of the last applied event ("start" before the first), for error messages.
  std::string_view last_event() const { return last_event_ ? name(*last_event_) : "start"; }
  void set_trace(TraceSink* sink) { trace_ = sink; }
  TraceSink* trace() const { return trace_; }

 private:
  friend class Simulator;
  void mark_plant_dirty() { plant_dirty_ = true; }
  void schedule(Time time, Phase phase, EventAction action, bool looks_only);
  void refuse_while_looking(const char* what) const;

  std::shared_ptr<const SimulationSpec> spec_;
  core::ExecutionSettings execution_;
  Time now_ = 0;
  EventQueue queue_;     // the dynamics' events
  EventQueue readouts_;  // Phase::record
  bool reading_out_ = false;
  bool looking_ = false;  // a looks-only event is running
  NetworkState network_;
  std::vector<std::optional<core::AttackInput>> attacks_;
  core::PlantLayout layout_;
  std::vector<std::shared_ptr<const core::DrivenBlock>> blocks_;
  std::vector<core::CascadeState> state_;  // one per axis
  core::CascadeModel model_;
  std::shared_ptr<const core::CascadeModel> shared_model_;  // model_ as of the last revision
  bool plant_dirty_ = true, blocks_dirty_ = true;
  std::uint64_t revision_ = 0;
  std::deque<Segment> recent_;
  Time lookback_ = -1;  // keep_segments_for's longest span (-1: none said, keep all)
  std::array<std::int64_t, kEventTypes> counts_{};
  std::int64_t total_events_ = 0;
  std::shared_ptr<void> digest_;  // OpenSSL EVP_MD_CTX
  TraceSink* trace_ = nullptr;
  std::optional<EventType> last_event_;  // none before the first
};

class Simulator {
 public:
  // `execution` reaches the participants through Context::execution(); the propagator
  // is made with the same settings by its caller.
  Simulator(std::shared_ptr<const SimulationSpec> spec,
            std::unique_ptr<core::Propagator> propagator, core::ExecutionSettings execution = {});
  void add(Participant& participant) { participants_.push_back(&participant); }
  void set_trace(TraceSink* sink) { context_.set_trace(sink); }
  // Called before each instant of the run, outside the dynamics (it sees nothing and
  // changes nothing): a caller that must be able to stop a long run (Ctrl-C in Python)
  // throws from it, and the run unwinds from there.
  void set_interruption_point(std::function<void()> poll) { interruption_point_ = std::move(poll); }

  // Runs [0, horizon); the final state is the state at the horizon.
  void run();
  Context& context() { return context_; }
  const Context& context() const { return context_; }
  const core::Propagator& propagator() const { return *propagator_; }

 private:
  void propagate(Time start, double h, const std::vector<core::CascadeState>& from,
                 std::vector<core::CascadeState>& to, bool readout);
  void refuse_non_finite(const std::vector<core::CascadeState>& state, Time t) const;
  void advance_to(Time t);
  Time look_before(Time next);  // the looks due before next; returns the (new) next change
  void look_at(Time at);
  void read_out_before(Time t);
  void apply_instant(Time t);
  void end_phase(Phase phase);

  Context context_;
  std::unique_ptr<core::Propagator> propagator_;
  std::vector<Participant*> participants_;
  std::function<void()> interruption_point_;
  std::vector<core::CascadeState> readout_state_;  // scratch: the state at a readout's instant
  // The looks' chain: the state at the latest look since the last event of the dynamics.
  std::vector<core::CascadeState> look_state_, look_scratch_;
  Time look_time_ = -1;
  Segment look_segment_;  // its buffers, lent to recent_segments() while a look runs
};

}  // namespace rescue::events
