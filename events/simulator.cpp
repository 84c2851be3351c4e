#include "events/simulator.hpp"

#include <openssl/evp.h>

#include <cstdio>
#include <cstring>

namespace rescue::events {
namespace {

std::vector<const core::AttackInput*> pointers(
    const std::vector<std::optional<core::AttackInput>>& a) {
  std::vector<const core::AttackInput*> out;
  for (const auto& x : a) out.push_back(x ? &*x : nullptr);
  return out;
}

EVP_MD_CTX* md(const std::shared_ptr<void>& p) {
  return static_cast<EVP_MD_CTX*>(p.get());
}

void hash_bytes(EVP_MD_CTX* ctx, const void* data, std::size_t n) {
  EVP_DigestUpdate(ctx, data, n);
}
void hash_i64(EVP_MD_CTX* ctx, std::int64_t v) {
  unsigned char b[8];
  for (int k = 0; k < 8; ++k)
    b[k] = static_cast<unsigned char>((static_cast<std::uint64_t>(v) >> (8 * k)) & 0xff);
  hash_bytes(ctx, b, 8);
}

}  // namespace

Context::Context(std::shared_ptr<const SimulationSpec> spec, core::ExecutionSettings execution)
    : spec_(std::move(spec)),
      execution_(execution),
      network_(spec_->agents()),
      attacks_(spec_->attacks.size()),
      layout_(spec_->protocol, pointers(attacks_)) {
  const int n = spec_->agents();
  state_.resize(spec_->dimension + spec_->shadows.size());
  for (int a = 0; a < spec_->dimension; ++a) {
    Eigen::VectorXd& plant = state_[a].plant;
    plant = Eigen::VectorXd::Zero(layout_.dim());
    for (int i = 0; i < n; ++i) {
      const int at = spec_->coordinate(i, a);
      plant[layout_.position(i)] = spec_->position[at] - spec_->formation[at];
      plant[layout_.velocity(i)] = spec_->velocity[at];
    }
  }
  for (std::size_t k = 0; k < spec_->shadows.size(); ++k) {
    Eigen::VectorXd& plant = state_[spec_->dimension + k].plant;
    plant = Eigen::VectorXd::Zero(layout_.dim());
    plant[spec_->shadows[k]] = 1;
  }
  digest_ = std::shared_ptr<void>(EVP_MD_CTX_new(),
                                  [](void* p) { EVP_MD_CTX_free(static_cast<EVP_MD_CTX*>(p)); });
  EVP_DigestInit_ex(md(digest_), EVP_sha256(), nullptr);
}

void Context::schedule(Time time, Phase phase, EventAction action) {
  schedule(time, phase, std::move(action), false);
}

void Context::schedule(Time time, Phase phase, EventAction action, bool looks_only) {
  if (phase == Phase::record) {
    readouts_.push(Event{time, phase, 0, std::move(action)});
    return;
  }
  if (reading_out_)
    throw std::logic_error("a readout (Phase::record) scheduled an event of the dynamics");
  queue_.push(Event{time, phase, 0, std::move(action), looks_only});
}

void Context::refuse_while_looking(const char* what) const {
  if (looking_)
    throw std::logic_error(std::string("an event that only looks called Context::") + what);
}

void Context::record(AppliedEvent event) {
  EVP_MD_CTX* h = md(digest_);
  hash_i64(h, event.time);
  const std::string_view type = name(event.type);
  hash_bytes(h, type.data(), type.size());
  hash_bytes(h, "", 1);  // the name's terminating zero, as the fingerprint always had
  hash_i64(h, static_cast<std::int64_t>(event.agents.size()));
  for (int a : event.agents) hash_i64(h, a);
  hash_i64(h, static_cast<std::int64_t>(event.links.size()));
  for (const auto& e : event.links) {
    hash_i64(h, e.i);
    hash_i64(h, e.j);
  }
  for (const auto& [k, v] : event.ids) {
    hash_bytes(h, k.data(), k.size() + 1);
    hash_i64(h, v);
  }
  ++counts_[static_cast<std::size_t>(event.type)];
  ++total_events_;
  last_event_ = event.type;
  if (trace_) trace_->applied(event, *this);
}

std::string Context::fingerprint() const {
  EVP_MD_CTX* copy = EVP_MD_CTX_new();
  EVP_MD_CTX_copy_ex(copy, md(digest_));
  unsigned char out[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_DigestFinal_ex(copy, out, &len);
  EVP_MD_CTX_free(copy);
  std::string hex;
  char buf[3];
  for (unsigned k = 0; k < len; ++k) {
    std::snprintf(buf, sizeof buf, "%02x", out[k]);
    hex += buf;
  }
  return hex;
}

void Context::set_attack(int k, core::AttackInput input) {
  refuse_while_looking("set_attack");
  const core::PlantLayout old = layout_;
  const core::PlantLayout next_layout = [&] {
    std::vector<const core::AttackInput*> after = pointers(attacks_);
    after[k] = &input;
    return core::PlantLayout(spec_->protocol, after);
  }();
  const int base = (spec_->protocol.sampled ? 3 : 2) * spec_->agents();
  for (int a = 0; a < state_axes(); ++a) {
    Eigen::VectorXd& plant = state_[a].plant;
    Eigen::VectorXd next = Eigen::VectorXd::Zero(next_layout.dim());
    next.head(base) = plant.head(base);
    for (std::size_t q = 0; q < attacks_.size(); ++q) {
      const int slot = static_cast<int>(q);
      if (slot == k && a < dimension())
        next.segment(next_layout.exo(slot), input.exo.dim()) = input.initial(a);
      else if (slot == k && !input.shadow_initial.empty())
        next.segment(next_layout.exo(slot), input.exo.dim()) =
            input.shadow_initial[a - dimension()];
      else if (attacks_[q])
        next.segment(next_layout.exo(slot), attacks_[q]->exo.dim()) =
            plant.segment(old.exo(slot), attacks_[q]->exo.dim());
    }
    plant = std::move(next);
  }
  attacks_[k] = std::move(input);
  layout_ = next_layout;
  plant_dirty_ = true;
}

const core::AttackInput* Context::attack(int k) const {
  return attacks_[k] ? &*attacks_[k] : nullptr;
}

int Context::add_block() {
  refuse_while_looking("add_block");
  blocks_.emplace_back();
  for (auto& axis : state_) axis.blocks.emplace_back();
  blocks_dirty_ = true;
  return static_cast<int>(blocks_.size()) - 1;
}

void Context::set_block(int id, std::shared_ptr<const core::DrivenBlock> model,
                        std::vector<Eigen::VectorXd> axis_states) {
  refuse_while_looking("set_block");
  if (axis_states.size() != state_.size())
    throw std::logic_error("set_block: expected one block state per axis");
  blocks_[id] = std::move(model);
  for (std::size_t a = 0; a < state_.size(); ++a) state_[a].blocks[id] = std::move(axis_states[a]);
  blocks_dirty_ = true;
}

void Context::set_block_model(int id, std::shared_ptr<const core::DrivenBlock> model) {
  refuse_while_looking("set_block_model");
  blocks_[id] = std::move(model);
  blocks_dirty_ = true;
}

const core::CascadeModel& Context::model() {
  if (plant_dirty_) {
    model_.plant = std::make_shared<const Eigen::SparseMatrix<double>>(
        core::plant_matrix(spec_->protocol, network_.edges(), pointers(attacks_)));
  }
  if (plant_dirty_ || blocks_dirty_) {
    model_.blocks = blocks_;
    shared_model_.reset();
    ++revision_;
    plant_dirty_ = blocks_dirty_ = false;
  }
  return model_;
}

Simulator::Simulator(std::shared_ptr<const SimulationSpec> spec,
                     std::unique_ptr<core::Propagator> propagator,
                     core::ExecutionSettings execution)
    : context_(std::move(spec), execution), propagator_(std::move(propagator)) {}

void Simulator::run() {
  Context& c = context_;
  for (Participant* p : participants_) p->start(c);
  c.schedule(0, Phase::network, [](Context&) {});  // the t = 0 commit sets up the network
  const Time horizon = c.spec().horizon;
  for (;;) {
    if (interruption_point_) interruption_point_();
    Time next = std::min(c.queue_.next_change().value_or(horizon), horizon);
    std::optional<Participant::Witness> first;
    if (next > c.now_) {
      for (Participant* p : participants_) {
        auto w = p->witness(c, next);
        if (w && w->time > c.now_ && w->time <= next && (!first || w->time < first->time))
          first = std::move(w);
      }
    }
    if (first) next = first->time;
    // A look that schedules a change before the crossing comes first: the crossing, the
    // first in (now, next], lies past the new next and is searched for again from there.
    next = look_before(next);
    if (first && first->time == next) c.schedule(next, Phase::network, std::move(first->action));
    read_out_before(next);
    if (next > c.now_) advance_to(next);
    if (next >= horizon) break;
    apply_instant(next);
  }
  for (Participant* p : participants_) p->finish(c);
}

Time Simulator::look_before(Time next) {
  Context& c = context_;
  while (!c.queue_.empty() && c.queue_.top().time < next) {
    if (interruption_point_) interruption_point_();
    const Time at = c.queue_.top().time;  // only looks are due before the next change
    read_out_before(at);
    look_at(at);
    if (const auto change = c.queue_.next_change()) next = std::min(next, *change);
  }
  return next;
}

void Simulator::look_at(Time at) {
  Context& c = context_;
  // The looks' own chain: from the state at the last event of the dynamics, or from the
  // previous look since then (one step length, whose exponential is reused).
  const bool chained = look_time_ > c.now_;
  const Time from = chained ? look_time_ : c.now_;
  propagate(from, to_seconds(at - from), chained ? look_state_ : c.state_, look_scratch_,
            /*readout=*/false);
  refuse_non_finite(look_scratch_, at);
  std::swap(look_state_, look_scratch_);
  look_time_ = at;
  // Readers of recent_segments() see the interval up to this instant, from the state at
  // the last event of the dynamics; it is taken back afterwards.
  c.recent_.push_back(std::move(look_segment_));
  Segment& seg = c.recent_.back();
  seg.start = c.now_;
  seg.end = at;
  if (!c.shared_model_) c.shared_model_ = std::make_shared<const core::CascadeModel>(c.model());
  seg.model = c.shared_model_;
  seg.axes = c.state_;
  struct View {
    Simulator& s;
    Time now;
    ~View() {
      Context& c = s.context_;
      c.looking_ = false;
      std::swap(c.state_, s.look_state_);
      c.now_ = now;
      s.look_segment_ = std::move(c.recent_.back());
      c.recent_.pop_back();
    }
  } view{*this, c.now_};
  std::swap(c.state_, look_state_);
  c.now_ = at;
  c.looking_ = true;
  while (!c.queue_.empty() && c.queue_.top().time == at && c.queue_.top().looks_only)
    c.queue_.pop().action(c);
}

void Simulator::propagate(Time start, double h, const std::vector<core::CascadeState>& from,
                          std::vector<core::CascadeState>& to, bool readout) {
  Context& c = context_;
  const core::CascadeModel& model = c.model();
  to.resize(from.size());
  try {
    if (readout)
      propagator_->read_out_axes(model, c.revision_, h, from, to);
    else
      propagator_->advance_axes(model, c.revision_, h, from, to);
  } catch (const core::PropagationError& e) {
    char msg[128];
    std::snprintf(msg, sizeof msg, " on [%.9g, %.9g] s (after event '%s')", to_seconds(start),
                  to_seconds(start) + h, std::string(c.last_event()).c_str());
    throw NumericalError(e.what() + std::string(msg));
  }
}

void Simulator::advance_to(Time t) {
  Context& c = context_;
  const core::CascadeModel& model = c.model();
  // The newest segment no reader needs any more lends its buffers to the new one. A
  // reader that said how far back it reads keeps every segment of that span, however
  // many; without one the ring holds kRecentSegments.
  std::optional<Segment> spare;
  while (!c.recent_.empty() && (c.lookback_ >= 0 ? c.recent_.front().end <= c.now_ - c.lookback_
                                                 : c.recent_.size() >= Context::kRecentSegments)) {
    spare = std::move(c.recent_.front());
    c.recent_.pop_front();
  }
  c.recent_.push_back(spare ? std::move(*spare) : Segment{});
  // The segment keeps the start state by swapping buffers (no copy); the propagator
  // writes the end state into the recycled buffer.
  Segment& seg = c.recent_.back();
  seg.start = c.now_;
  seg.end = t;
  if (!c.shared_model_) c.shared_model_ = std::make_shared<const core::CascadeModel>(model);
  seg.model = c.shared_model_;
  std::swap(seg.axes, c.state_);
  propagate(c.now_, to_seconds(t - c.now_), seg.axes, c.state_, /*readout=*/false);
  refuse_non_finite(c.state_, t);
  c.now_ = t;
}

void Simulator::refuse_non_finite(const std::vector<core::CascadeState>& state, Time t) const {
  const Context& c = context_;
  // x * 0 is 0 for finite x and NaN otherwise: one vectorised sum per vector, where
  // allFinite's early exit tests element by element (7% of the N = 1000 scale run).
  double zero = 0;
  for (const auto& axis : state) {
    zero += (axis.plant.array() * 0.0).sum();
    for (const auto& b : axis.blocks) zero += (b.array() * 0.0).sum();
  }
  if (zero != 0.0) {
    char msg[160];
    std::snprintf(msg, sizeof msg,
                  "non-finite state at t = %.9g s (after event '%s' at t = %.9g s)", to_seconds(t),
                  std::string(c.last_event()).c_str(), to_seconds(c.now_));
    throw NumericalError(msg);
  }
}

// The readouts due before t: each sees the state at its instant, propagated from the
// present one into scratch, while the run's own state and clock stay where they are.
void Simulator::read_out_before(Time t) {
  Context& c = context_;
  while (!c.readouts_.empty() && c.readouts_.top().time < t) {
    const Time at = c.readouts_.top().time;
    const Time now = c.now_;
    if (at > now) propagate(now, to_seconds(at - now), c.state_, readout_state_, /*readout=*/true);
    // The readout's view: its instant and state, restored however it ends.
    struct View {
      Context& c;
      std::vector<core::CascadeState>& other;
      Time now;
      bool swapped;
      ~View() {
        c.reading_out_ = false;
        if (swapped) std::swap(c.state_, other);
        c.now_ = now;
      }
    } view{c, readout_state_, now, at > now};
    if (view.swapped) std::swap(c.state_, readout_state_);
    c.now_ = at;
    c.reading_out_ = true;
    while (!c.readouts_.empty() && c.readouts_.top().time == at) c.readouts_.pop().action(c);
  }
}

void Simulator::apply_instant(Time t) {
  Context& c = context_;
  bool any = false;
  Phase phase = Phase::network;
  while (!c.queue_.empty() && c.queue_.top().time == t) {
    Event e = c.queue_.pop();
    if (any && e.phase != phase) end_phase(phase);
    any = true;
    phase = e.phase;
    e.action(c);
  }
  if (any) end_phase(phase);
  // This instant's readouts come after its events (the record phase is the last).
  c.reading_out_ = true;
  while (!c.readouts_.empty() && c.readouts_.top().time == t) c.readouts_.pop().action(c);
  c.reading_out_ = false;
}

void Simulator::end_phase(Phase phase) {
  if (phase != Phase::network && phase != Phase::isolation) return;
  Context& c = context_;
  if (!c.network_.commit()) return;
  c.mark_plant_dirty();
  for (Participant* p : participants_) p->network_changed(c);
  if (c.trace_) c.trace_->network_committed(c);
}

}  // namespace rescue::events
