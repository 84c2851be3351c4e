#pragma once
// Algorithm 1: every cooperative agent runs a local observer (2-hop or 1-hop),
// tests the residual of each 1-hop neighbour against a threshold at its sample
// instants, and cuts the link to any neighbour it flags.
#include <array>
#include <functional>
#include <map>
#include <set>

#include "core/crossings.hpp"
#include "detectors/defence.hpp"
#include "detectors/local_model.hpp"
#include "detectors/observer_models.hpp"
#include "detectors/observer_parameters.hpp"

namespace rescue::detectors {

// Receives every tested residual: (time, detector, neighbour, r, threshold).
using ResidualSink = std::function<void(events::Time, int, int, double, double)>;

// One residual test as `rescue reach` needs it (docs/reach.md): the tested residual's
// axes and, per shadow column (events::SimulationSpec::shadows), that column's residual,
// so the residual of every initial state is axes + columns * perturbation. The sink may
// throw to stop the run before the test decides.
struct ResidualTest {
  events::Time time = 0;
  int detector = 0, neighbour = 0;
  double residual = 0, threshold = 0;  // as tested: |r| on a line, ||r|| in R^d
  std::vector<double> axes;            // r_a, measurement noise included
  std::vector<double> columns;         // one per shadow column, noise-free
};
using ResidualTestSink = std::function<void(const ResidualTest&)>;

class ObserverDefence final : public Defence {
 public:
  ObserverDefence(const ObserverParameters& detector, Measured measured,
                  const events::SimulationSpec& spec);

  void start(events::Context&) override;
  void network_changed(events::Context&) override;

  const std::vector<Detection>& detections() const override { return detections_; }
  const std::vector<Isolation>& isolations() const override { return isolations_; }
  void set_residual_sink(ResidualSink sink) { sink_ = std::move(sink); }
  void set_residual_test_sink(ResidualTestSink sink) { test_sink_ = std::move(sink); }

  // For tests and checks: the observers' current local models and last
  // re-initialisation times.
  const LocalModel& model(int agent) const { return observers_.at(index_.at(agent)).model; }
  events::Time last_reset(int agent) const { return observers_.at(index_.at(agent)).reset_time; }

 private:
  struct Observer {
    int agent = 0, block = 0;
    LocalModel model;
    bool initialised = false;
    events::Time reset_time = 0;
    core::ResidualThreshold theorem;  // kind theorem: eq. res_threshold since the last change
  };

  /// @name Events
  //@{
  void sample(events::Context&);                              // every observer's tests
  void isolate(events::Context&, int detector, int suspect);  // cuts the link for good
  //@}

  std::vector<int> affected_agents(const core::EdgeList& before, const core::EdgeList& after,
                                   const std::vector<std::vector<int>>& adjacency) const;
  // What crossing_time needs of a propagated segment for neighbour k's residual: the
  // observer's joint view, its balanced scaling, the residual's two entries and the
  // larger of their scales.
  struct ResidualView {
    Eigen::SparseMatrix<double> m;
    core::LogNormScaling scaling;
    std::array<std::pair<int, double>, 2> residual;
    double widest_scale = 0;
  };
  ResidualView residual_view(const events::Context& c, const events::Segment& seg,
                             const Observer& o, int k) const;
  events::Time crossing_origin(const Observer& o) const;  // crossings are looked for after it
  double crossing_time(const events::Context& c, const Observer& o, int k, events::Time t) const;
  class ResidualWitness;  // crossing_time's witness function (observers.cpp)
  core::TaylorModel threshold_model(const Observer& o, double at, double h, int terms) const;
  // crossing_time: a crossing no deeper than this fraction of eps may be passed over.
  static constexpr double kCrossingTolerance = 1e-12;
  double threshold_at(const Observer& o, events::Time t) const;
  // The observer's threshold as a constant or an exponential, with its t0 (seconds).
  Threshold threshold_of(const Observer& o, double& t0) const;
  // kind theorem: restarts eq. res_threshold at the observer's model change (now).
  void restart_theorem_threshold(Observer& o, const std::shared_ptr<const core::DrivenBlock>& block,
                                 bool reset, double now);

  /// @name Configuration (fixed for the run)
  //@{
  ObserverParameters detector_;
  Measured measured_;
  core::Protocol protocol_;
  std::uint64_t seed_;
  //@}

  /// @name Run state
  //@{
  std::vector<Observer> observers_;   // the cooperative agents', ascending
  std::map<int, std::size_t> index_;  // agent -> its observer
  std::set<std::pair<int, int>> detected_;
  LinkCuts cuts_;
  std::vector<Detection> detections_;
  std::vector<Isolation> isolations_;
  core::EdgeList edges_;                     // the network the observers were built for
  std::vector<std::vector<int>> adjacency_;  // and its neighbour lists
  bool configured_ = false;
  ResidualSink sink_;
  ResidualTestSink test_sink_;
  //@}

  /// @name Memo of what depends on the graph alone (no result depends on it)
  //@{
  ObserverModels cache_;
  std::map<std::shared_ptr<const core::DrivenBlock>, core::ExponentialBound> modal_bounds_;
  //@}

  /// @name Scratch of sample(), reused between samples
  //@{
  static constexpr int kResidualsPerItem = 32;  // a batch of residual tests is one item
  std::vector<int> first_residual_;             // observer q's residuals start here
  std::vector<double> residuals_, thresholds_;
  ResidualTest test_;  // what the test sink is handed
  //@}
};

}  // namespace rescue::detectors
