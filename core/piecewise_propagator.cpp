#include <cmath>
#include <string>

#include "core/propagator.hpp"

namespace rescue::core {
namespace {

// An event-free interval with ||h M||_1 above kPieceNorm is advanced as the fewest equal
// pieces that each stay within it: every propagator then meets only steps it is accurate
// on (a Taylor plan of a few thousand terms, a dense exponential of a dozen squarings),
// and, since the pieces are equal, the per-step work of the cached ones (dense, cascade)
// is done once for all of them.
class PiecewisePropagator final : public Propagator {
 public:
  explicit PiecewisePropagator(std::unique_ptr<Propagator> inner) : inner_(std::move(inner)) {}

  void advance(const CascadeModel& model, std::uint64_t revision, double h,
               const CascadeState& from, CascadeState& to) override {
    in_pieces(model, revision, h, from, to,
              [&](double piece, const CascadeState& a, CascadeState& b) {
                inner_->advance(model, revision, piece, a, b);
              });
  }
  void read_out(const CascadeModel& model, std::uint64_t revision, double h,
                const CascadeState& from, CascadeState& to) override {
    in_pieces(model, revision, h, from, to,
              [&](double piece, const CascadeState& a, CascadeState& b) {
                inner_->read_out(model, revision, piece, a, b);
              });
  }
  void advance_axes(const CascadeModel& model, std::uint64_t revision, double h,
                    const std::vector<CascadeState>& from, std::vector<CascadeState>& to) override {
    in_pieces(model, revision, h, from, to,
              [&](double piece, const std::vector<CascadeState>& a, std::vector<CascadeState>& b) {
                inner_->advance_axes(model, revision, piece, a, b);
              });
  }
  void read_out_axes(const CascadeModel& model, std::uint64_t revision, double h,
                     const std::vector<CascadeState>& from,
                     std::vector<CascadeState>& to) override {
    in_pieces(model, revision, h, from, to,
              [&](double piece, const std::vector<CascadeState>& a, std::vector<CascadeState>& b) {
                inner_->read_out_axes(model, revision, piece, a, b);
              });
  }
  std::string_view name() const override { return inner_->name(); }

 private:
  template <class State, class Step>
  void in_pieces(const CascadeModel& model, std::uint64_t revision, double h, const State& from,
                 State& to, const Step& step) {
    const long long n = pieces(model, revision, h);
    if (n == 1) return step(h, from, to);
    const double piece = h / static_cast<double>(n);
    State scratch;
    step(piece, from, to);
    for (long long k = 1; k < n; ++k) {
      std::swap(scratch, to);
      step(piece, scratch, to);
    }
  }

  long long pieces(const CascadeModel& model, std::uint64_t revision, double h) {
    if (revision != revision_ || !measured_) {
      norm_ = norm1(model);
      revision_ = revision;
      measured_ = true;
    }
    const double n = std::ceil(norm_ * h / kPieceNorm);
    if (n <= 1) return 1;
    if (!(n <= kMaxPieces))
      throw PropagationError("step too stiff: ||h M||_1 = " + std::to_string(norm_ * h) +
                             " (h = " + std::to_string(h) + " s) would take more than " +
                             std::to_string(static_cast<long long>(kMaxPieces)) +
                             " pieces of ||h M||_1 <= " + std::to_string(kPieceNorm));
    return static_cast<long long>(n);
  }

  std::unique_ptr<Propagator> inner_;
  std::uint64_t revision_ = 0;
  bool measured_ = false;
  double norm_ = 0;
};

}  // namespace

std::unique_ptr<Propagator> make_piecewise(std::unique_ptr<Propagator> inner) {
  return std::make_unique<PiecewisePropagator>(std::move(inner));
}

}  // namespace rescue::core
