#pragma once
// Algorithm 1: every cooperative agent runs a local observer (2-hop or 1-hop),
// tests the residual of each 1-hop neighbour against a threshold at its sample
// instants, and cuts the link to any neighbour it flags.
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <unordered_map>

#include "detectors/defence.hpp"
#include "detectors/local_model.hpp"

namespace rescue::detectors {

// A reconfigured observer whose A^I - H C is not Hurwitz (bad gain): stops the run.
class GainError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Receives every tested residual: (time, detector, neighbour, r, threshold).
using ResidualSink = std::function<void(events::Time, int, int, double, double)>;

class ObserverDefence final : public Defence {
 public:
  ObserverDefence(const DetectorSpec& detector, const events::SimulationSpec& spec);

  void start(events::Context&) override;
  void network_changed(events::Context&) override;
  void handle(const events::Event&, events::Context&) override;

  const std::vector<Detection>& detections() const override { return detections_; }
  const std::vector<Isolation>& isolations() const override { return isolations_; }
  void set_residual_sink(ResidualSink sink) { sink_ = std::move(sink); }

  // For tests: the observers' current local models and last re-initialisation times.
  const LocalModel& model(int agent) const { return observers_.at(index_.at(agent)).model; }
  events::Time last_reset(int agent) const { return observers_.at(index_.at(agent)).reset_time; }

 private:
  struct Observer {
    int agent = 0, block = 0;
    LocalModel model;
    bool initialised = false;
    events::Time reset_time = 0;
  };
  void sample(events::Time t, events::Context& c);
  // The interned block of each model (agents[k] owns models[k]); throws GainError for
  // the first, in that order, that is not Hurwitz.
  std::vector<std::shared_ptr<const core::DrivenBlock>> blocks_for(
      const std::vector<const LocalModel*>& models, const std::vector<int>& agents, events::Time t);
  // Threads for a parallel loop over `items` independent pieces of per-agent work.
  static int parallel_workers(int items);
  // From 512 agents (a parallel region costs this VM about as much as 64 agents'
  // models: the N = 125 scale case ran 1.7 s on two threads with 64, 1.4 s with 512).
  static constexpr int kParallelItems = 512;
  static constexpr int kResidualsPerItem = 32;  // residual tests go parallel from 16384
  std::vector<int> affected_agents(const core::EdgeList& before, const core::EdgeList& after,
                                   const std::vector<std::vector<int>>& adjacency) const;
  double crossing_time(const events::Context& c, const Observer& o, int k, events::Time t) const;
  double threshold_at(const Observer& o, events::Time t) const;
  static core::EdgeList hurwitz_key(const LocalModel& model);
  [[noreturn]] static void not_hurwitz(const core::DrivenBlock& block, int agent, events::Time t);

  DetectorSpec detector_;
  core::Protocol protocol_;
  std::uint64_t seed_;
  std::vector<Observer> observers_;
  std::map<int, std::size_t> index_;
  std::set<std::pair<int, int>> detected_;
  std::set<core::Edge> cut_;
  std::vector<Detection> detections_;
  std::vector<Isolation> isolations_;
  std::map<core::EdgeList, bool> hurwitz_;  // by local edge set and size, see hurwitz_key
  struct ModelHash {
    std::size_t operator()(const LocalModel& m) const;
  };
  static constexpr std::size_t kMaxInternedBlocks = 200'000;
  std::unordered_map<LocalModel, std::shared_ptr<const core::DrivenBlock>, ModelHash> blocks_;
  core::EdgeList edges_;                     // the network the observers were built for
  std::vector<std::vector<int>> adjacency_;  // and its neighbour lists
  bool configured_ = false;
  ResidualSink sink_;
  // Every observer's model (by observer index) for networks seen before, by edges_hash.
  struct NetworkModels {
    core::EdgeList edges;
    std::vector<LocalModel> models;
  };
  static std::uint64_t edges_hash(const core::EdgeList& edges);
  static constexpr std::size_t kMaxNetworks = 64;
  std::unordered_map<std::uint64_t, NetworkModels> network_models_;
  std::vector<int> first_residual_;  // sample(): observer q's residuals start here
  std::vector<double> residuals_, thresholds_;
};

}  // namespace rescue::detectors
