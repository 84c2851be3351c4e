#pragma once
// The network as the run sees it: the topology's base links, minus links under
// DoS, minus lost packets, minus isolated links. Changes accumulate and are
// committed once per same-instant class, so observers reconfigure once.
#include <map>
#include <vector>

#include "core/graph_types.hpp"

namespace rescue::events {

class NetworkState {
 public:
  explicit NetworkState(int agents) : n_(agents), adj_(agents) {}

  void set_base(core::EdgeList edges);
  void set_link(core::Edge e, bool on);         // proximity: one base link appears or goes
  void dos_begin(const core::EdgeList& links);  // empty list: every link
  void dos_end(const core::EdgeList& links);
  void set_lost(core::EdgeList lost);
  void isolate(core::Edge e);  // for good

  // Recomputes the effective links; true if they changed (always true the first time).
  bool commit();

  int agents() const { return n_; }
  const core::EdgeList& edges() const { return effective_; }
  const std::vector<int>& neighbours(int i) const { return adj_[i]; }
  const std::vector<std::vector<int>>& adjacency() const { return adj_; }  // of edges()
  const core::EdgeList& base() const { return base_; }
  const core::EdgeList& isolated() const { return isolated_; }
  const core::EdgeList& lost() const { return lost_; }
  const core::EdgeList& ever_base() const { return ever_base_; }  // base links seen so far
  bool dos_active() const { return dos_all_ > 0 || !dos_links_.empty(); }

 private:
  int n_;
  core::EdgeList base_, lost_, isolated_, effective_, ever_base_;
  int dos_all_ = 0;
  std::map<core::Edge, int> dos_links_;  // active partial windows per link
  std::vector<std::vector<int>> adj_;
  bool committed_once_ = false;
};

}  // namespace rescue::events
