#include "events/network.hpp"

#include <algorithm>
#include <iterator>

namespace rescue::events {

void NetworkState::set_base(core::EdgeList edges) {
  core::normalize(edges);
  base_ = std::move(edges);
}

void NetworkState::set_link(core::Edge e, bool on) {
  auto it = std::lower_bound(base_.begin(), base_.end(), e);
  const bool present = it != base_.end() && *it == e;
  if (on && !present) base_.insert(it, e);
  if (!on && present) base_.erase(it);
}

void NetworkState::dos_begin(const core::EdgeList& links) {
  if (links.empty()) ++dos_all_;
  for (const auto& e : links) ++dos_links_[e];
}

void NetworkState::dos_end(const core::EdgeList& links) {
  if (links.empty()) --dos_all_;
  for (const auto& e : links)
    if (--dos_links_[e] == 0) dos_links_.erase(e);
}

void NetworkState::set_lost(core::EdgeList lost) {
  core::normalize(lost);
  lost_ = std::move(lost);
}

void NetworkState::isolate(core::Edge e) {
  auto it = std::lower_bound(isolated_.begin(), isolated_.end(), e);
  if (it == isolated_.end() || !(*it == e)) isolated_.insert(it, e);
}

bool NetworkState::commit() {
  core::EdgeList merged;
  std::set_union(ever_base_.begin(), ever_base_.end(), base_.begin(), base_.end(),
                 std::back_inserter(merged));
  ever_base_ = std::move(merged);

  core::EdgeList next;
  if (dos_all_ == 0) {
    for (const auto& e : base_) {
      if (dos_links_.count(e)) continue;
      if (std::binary_search(lost_.begin(), lost_.end(), e)) continue;
      if (std::binary_search(isolated_.begin(), isolated_.end(), e)) continue;
      next.push_back(e);
    }
  }
  const bool changed = !committed_once_ || next != effective_;
  committed_once_ = true;
  if (changed) {
    effective_ = std::move(next);
    adj_ = core::adjacency(n_, effective_);
  }
  return changed;
}

}  // namespace rescue::events
