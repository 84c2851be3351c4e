#include "events/schedules.hpp"

#include <algorithm>
#include <cmath>

#include "events/proximity.hpp"

namespace rescue::events {
// ---- topology -------------------------------------------------------------

void TopologySchedule::start(Context& c) {
  const auto& t = c.spec().topology;
  if (t.kind == TopologySpec::Kind::proximity) {
    const core::EdgeList edges = links_within_radius(c);
    c.network().set_base(edges);
    c.record(
        {.time = 0, .type = EventType::topology, .links = edges, .values = {{"radius", t.radius}}});
    return;
  }
  mode_index_ = 0;
  if (t.kind == TopologySpec::Kind::switches) {
    while (mode_index_ < t.switches.size() && t.switches[mode_index_].first == 0) ++mode_index_;
    const int first = mode_index_ > 0 ? t.switches[mode_index_ - 1].second : 0;
    c.network().set_base(t.modes[first]);
    c.record({.time = 0, .type = EventType::mode_switch, .ids = {{"mode", first}}});
  } else {
    c.network().set_base(t.modes[0]);
    c.record({.time = 0, .type = EventType::mode_switch, .ids = {{"mode", 0}}});
  }
  schedule_next(c, 0, mode_index_);
}

void TopologySchedule::schedule_next(Context& c, Time now, std::size_t index) {
  const auto& t = c.spec().topology;
  if (t.kind == TopologySpec::Kind::periodic) {
    if (t.modes.size() > 1)
      c.schedule(now + t.dwell[index % t.modes.size()], Phase::network,
                 &TopologySchedule::switch_mode, this);
  } else if (index < t.switches.size()) {
    c.schedule(t.switches[index].first, Phase::network, &TopologySchedule::switch_mode, this);
  }
}

void TopologySchedule::toggle_links(Context& c, const core::EdgeList& links) {
  proximity_.changed_at = c.now();
  proximity_.changed = links;
  for (const core::Edge& link : links) {
    const auto& base = c.network().base();
    const bool on = !std::binary_search(base.begin(), base.end(), link);
    c.network().set_link(link, on);
    c.record(
        {.time = c.now(), .type = on ? EventType::link_up : EventType::link_down, .links = {link}});
  }
}

void TopologySchedule::switch_mode(Context& c) {
  const auto& t = c.spec().topology;
  int mode;
  if (t.kind == TopologySpec::Kind::periodic) {
    mode_index_ = (mode_index_ + 1) % t.modes.size();
    mode = static_cast<int>(mode_index_);
  } else {
    mode = t.switches[mode_index_].second;
    ++mode_index_;
  }
  c.network().set_base(t.modes[mode]);
  c.record({.time = c.now(), .type = EventType::mode_switch, .ids = {{"mode", mode}}});
  schedule_next(c, c.now(), mode_index_);
}

// Proximity: the first certified change of a pair's link state (events/proximity.hpp).
std::optional<Participant::Witness> TopologySchedule::witness(Context& c, Time t1) {
  if (c.spec().topology.kind != TopologySpec::Kind::proximity) return std::nullopt;
  auto change = first_proximity_change(c, t1, proximity_);
  if (!change) return std::nullopt;
  return Witness{change->time,
                 make_action(&TopologySchedule::toggle_links, this, std::move(change->links))};
}

// ---- DoS ------------------------------------------------------------------

void DosSchedule::start(Context& c) {
  windows_ = dos_windows(c.spec());
  for (std::size_t k = 0; k < windows_.size(); ++k) {
    const int window = static_cast<int>(k);
    c.schedule(windows_[k].start, Phase::network, &DosSchedule::window_start, this, window);
    c.schedule(windows_[k].end, Phase::network, &DosSchedule::window_end, this, window);
  }
}

void DosSchedule::window_start(Context& c, int window) {
  const DosWindow& w = windows_[window];
  c.network().dos_begin(w.links);
  c.record({.time = c.now(),
            .type = EventType::dos_start,
            .links = w.links,
            .ids = {{"window", window}}});
}

void DosSchedule::window_end(Context& c, int window) {
  const DosWindow& w = windows_[window];
  c.network().dos_end(w.links);
  c.record(
      {.time = c.now(), .type = EventType::dos_end, .links = w.links, .ids = {{"window", window}}});
}

// ---- packet loss ------------------------------------------------------------

void PacketLossSchedule::start(Context& c) {
  if (c.spec().packet_loss.kind != PacketLossSpec::Kind::none)
    c.schedule(0, Phase::network, &PacketLossSchedule::slot_begins, this);
}

bool PacketLossSchedule::lost_in_slot(const Context& c, core::Edge e, std::int64_t slot) {
  const auto& spec = c.spec().packet_loss;
  auto draw = [&](std::int64_t k, std::uint64_t what) {
    core::RandomStream r(
        c.spec().seed,
        {static_cast<std::uint64_t>(core::Stream::packet_loss), static_cast<std::uint64_t>(e.i),
         static_cast<std::uint64_t>(e.j), static_cast<std::uint64_t>(k), what});
    return r.uniform();
  };
  if (spec.kind == PacketLossSpec::Kind::bernoulli) return draw(slot, 0) < spec.p;
  Chain& ch = chains_[e];
  for (std::int64_t k = ch.slot + 1; k <= slot; ++k) {
    if (k > 0) ch.bad = ch.bad ? !(draw(k, 1) < spec.p_bad_good) : (draw(k, 1) < spec.p_good_bad);
    ch.slot = k;
  }
  return draw(slot, 2) < (ch.bad ? spec.loss_bad : spec.loss_good);
}

void PacketLossSchedule::slot_begins(Context& c) {
  const auto& spec = c.spec().packet_loss;
  const std::int64_t slot = c.now() / spec.slot;
  const core::EdgeList candidates = c.spec().topology.kind == TopologySpec::Kind::proximity
                                        ? c.network().base()
                                        : union_of_modes(c.spec().topology);
  core::EdgeList lost;
  for (const auto& link : candidates)
    if (lost_in_slot(c, link, slot)) lost.push_back(link);
  if (lost != lost_) {
    lost_ = lost;
    c.network().set_lost(lost);
    c.record(
        {.time = c.now(), .type = EventType::packet_loss, .links = lost, .ids = {{"slot", slot}}});
  }
  c.schedule((slot + 1) * spec.slot, Phase::network, &PacketLossSchedule::slot_begins, this);
}

// ---- attacks ----------------------------------------------------------------

void AttackSchedule::start(Context& c) {
  const auto& attacks = c.spec().attacks;
  captured_position_.assign(attacks.size(), std::vector<double>(c.state_axes(), 0.0));
  for (std::size_t k = 0; k < attacks.size(); ++k) {
    const AttackSpec& a = attacks[k];
    const int attack = static_cast<int>(k);
    c.schedule(a.start, Phase::attack, &AttackSchedule::activate, this, attack);
    std::vector<double> bps;
    for (const AttackLaw& law : a.laws) {
      if (const auto* s = std::get_if<core::Signal>(&law)) {
        auto b = core::breakpoints(*s);
        bps.insert(bps.end(), b.begin(), b.end());
      } else {
        const auto& f = std::get<Feedback>(law);
        for (const auto* s : {&f.position, &f.velocity, &f.feedforward}) {
          auto b = core::breakpoints(*s);
          bps.insert(bps.end(), b.begin(), b.end());
        }
      }
    }
    if (a.laws.size() > 1 || !std::holds_alternative<core::Signal>(a.laws[0])) {
      std::sort(bps.begin(), bps.end());
      bps.erase(std::unique(bps.begin(), bps.end()), bps.end());
    }
    for (double s : bps)
      c.schedule(a.start + from_seconds(s), Phase::attack, &AttackSchedule::next_segment, this,
                 attack);
  }
}

// One axis's exosystem: the signal's, or the feedback law's reference terms.
core::Exosystem AttackSchedule::axis_exosystem(const AttackLaw& law, double anchor,
                                               double s) const {
  if (const auto* sig = std::get_if<core::Signal>(&law)) return core::exosystem_at(*sig, s);
  const auto& f = std::get<Feedback>(law);
  const core::Signal at_start{core::Polynomial{{anchor}}};
  return core::weighted_sum({{1.0, core::exosystem_at(f.feedforward, s)},
                             {f.kp, core::exosystem_at(f.position, s)},
                             {f.kv, core::exosystem_at(f.velocity, s)},
                             {f.kp, core::exosystem_at(at_start, s)}});
}

core::AttackInput AttackSchedule::input_at(const Context& c, int k, double s) const {
  const AttackSpec& a = c.spec().attacks[k];
  core::AttackInput in{a.agent, a.mode, {}, 0, 0, {}};
  if (const auto* f = std::get_if<Feedback>(&a.laws[0])) {
    in.kp = f->kp;
    in.kv = f->kv;
  }
  if (!a.direction.empty()) {  // one law along u: its exosystem, axis a starting at u_a x0
    const AttackLaw& law = a.laws[0];
    if (const auto* sig = std::get_if<core::Signal>(&law)) {
      in.exo = core::exosystem_at(*sig, s);
      for (double u : a.direction) in.axis_initial.push_back(u * in.exo.initial);
      return in;
    }
    // Feedback: the reference terms along u, the anchor (p~_i at the start) per axis.
    const auto& f = std::get<Feedback>(law);
    const core::Exosystem ff = core::exosystem_at(f.feedforward, s),
                          pos = core::exosystem_at(f.position, s),
                          vel = core::exosystem_at(f.velocity, s);
    in.exo =
        core::weighted_sum({{1.0, ff},
                            {f.kp, pos},
                            {f.kv, vel},
                            {f.kp, core::exosystem_at(core::Signal{core::Polynomial{{0.0}}}, s)}});
    for (std::size_t q = 0; q < captured_position_[k].size(); ++q) {
      // A shadow column starts only the anchor, the part that is linear in the state.
      const double u = q < a.direction.size() ? a.direction[q] : 0.0;
      Eigen::VectorXd x0(in.exo.dim());
      x0 << u * ff.initial, u * pos.initial, u * vel.initial, captured_position_[k][q];
      (q < a.direction.size() ? in.axis_initial : in.shadow_initial).push_back(std::move(x0));
    }
    return in;
  }
  if (a.laws.size() == 1) {
    in.exo = axis_exosystem(a.laws[0], captured_position_[k][0], s);
    add_shadow_anchors(c, in, k, a.laws[0], 0, s);
    return in;
  }
  // In R^d: the axes' exosystems stacked, the output their sum; axis a starts its own
  // block and leaves the others at zero, so its input is its own law's.
  std::vector<std::pair<double, core::Exosystem>> axes;
  for (std::size_t q = 0; q < a.laws.size(); ++q)
    axes.emplace_back(1.0, axis_exosystem(a.laws[q], captured_position_[k][q], s));
  in.exo = core::weighted_sum(axes);
  int first_feedback = -1, first_at = 0;
  for (int q = 0, at = 0; q < static_cast<int>(axes.size()); ++q) {
    const int d = axes[q].second.dim();
    in.axis_initial.push_back(Eigen::VectorXd::Zero(in.exo.dim()));
    in.axis_initial.back().segment(at, d) = axes[q].second.initial;
    if (first_feedback < 0 && std::holds_alternative<Feedback>(a.laws[q])) {
      first_feedback = q;
      first_at = at;
    }
    at += d;
  }
  // Every axis's anchor enters its input as kp times itself (kp is shared): a shadow
  // column's anchor goes in the first feedback law's block.
  if (first_feedback >= 0) add_shadow_anchors(c, in, k, a.laws[first_feedback], first_at, s);
  return in;
}

// Shadow columns (SimulationSpec::shadows) start law q's block at offset `at` with their
// own anchor and no forcing: the exosystem's start is affine in the anchor, so that part
// is its start with the anchor less its start with 0. A signal has no anchor: nothing.
void AttackSchedule::add_shadow_anchors(const Context& c, core::AttackInput& in, int k,
                                        const AttackLaw& law, int at, double s) const {
  if (!std::holds_alternative<Feedback>(law)) return;
  const Eigen::VectorXd zero = axis_exosystem(law, 0.0, s).initial;
  for (int col = c.dimension(); col < c.state_axes(); ++col) {
    in.shadow_initial.push_back(Eigen::VectorXd::Zero(in.exo.dim()));
    in.shadow_initial.back().segment(at, zero.size()) =
        axis_exosystem(law, captured_position_[k][col], s).initial - zero;
  }
}

void AttackSchedule::activate(Context& c, int attack) {
  const AttackSpec& a = c.spec().attacks[attack];
  for (int axis = 0; axis < c.state_axes(); ++axis)
    captured_position_[attack][axis] = c.position(a.agent, axis);
  c.set_attack(attack, input_at(c, attack, to_seconds(c.now() - a.start)));
  c.record({.time = c.now(),
            .type = EventType::attack_start,
            .agents = {a.agent},
            .ids = {{"attack", attack}}});
}

void AttackSchedule::next_segment(Context& c, int attack) {
  const AttackSpec& a = c.spec().attacks[attack];
  c.set_attack(attack, input_at(c, attack, to_seconds(c.now() - a.start)));
  c.record({.time = c.now(),
            .type = EventType::attack_segment,
            .agents = {a.agent},
            .ids = {{"attack", attack}}});
}

// ---- state sampling -----------------------------------------------------------

void StateSampler::start(Context& c) {
  c.schedule(0, Phase::record, &StateSampler::sample, this);
}

void StateSampler::sample(Context& c) {
  if (c.trace()) c.trace()->sample(c);
  c.schedule(c.now() + dt_, Phase::record, &StateSampler::sample, this);
}

void StateSampler::finish(Context& c) {
  if (c.trace()) c.trace()->sample(c);
}

std::vector<std::unique_ptr<Participant>> make_schedules(const SimulationSpec& spec) {
  std::vector<std::unique_ptr<Participant>> out;
  out.push_back(std::make_unique<TopologySchedule>());
  if (!spec.dos.windows.empty() || spec.dos.bernoulli)
    out.push_back(std::make_unique<DosSchedule>());
  if (spec.packet_loss.kind != PacketLossSpec::Kind::none)
    out.push_back(std::make_unique<PacketLossSchedule>());
  if (!spec.attacks.empty()) out.push_back(std::make_unique<AttackSchedule>());
  return out;
}

}  // namespace rescue::events
