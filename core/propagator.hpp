#pragma once
// Exact propagation of the cascade between two events.
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "core/cascade.hpp"
#include "core/parallel.hpp"

namespace rescue::core {

// A propagation that cannot be trusted (exponential inaccurate, step far too stiff).
class PropagationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A posteriori check of a dense exponential: Phi(h) against Phi(h/3)^3 (semigroup),
// relative in the max norm; throws PropagationError above kSemigroupTolerance (or if
// Phi is not finite). The split is by 3, not 2: scaling and squaring computes
// Phi(h/2)^2 with exactly the arithmetic of Phi(h), so that comparison is always 0,
// while h/3 takes another path and exposes the error (a stiff step, ||hM|| ~ 1e12,
// gives a relative difference ~ 0.3 where Phi(h/2)^2 agrees to the last bit).
// Steps with ||hM||_1 <= kPadeExactNorm need no squaring (Higham 2005, "The scaling and
// squaring method for the matrix exponential revisited": the [13/13] Pade approximant
// alone has backward error below the unit roundoff there), so only the finiteness
// test is made for them: the a posteriori check is for the steps squaring can spoil.
inline constexpr double kSemigroupTolerance = 1e-9;
inline constexpr double kPadeExactNorm = 5.37;  // theta_13 of Higham 2005, Table 2.3
void check_semigroup(const Eigen::MatrixXd& m, double h, const Eigen::MatrixXd& phi);

class Propagator {
 public:
  virtual ~Propagator() = default;
  // Writes to `to` the state h > 0 seconds after `from` (`to` may hold anything; it
  // is reshaped). `revision` changes exactly when `model` does, so per-model work
  // (assembly, exponentials, plans) is done once per revision.
  virtual void advance(const CascadeModel& model, std::uint64_t revision, double h,
                       const CascadeState& from, CascadeState& to) = 0;
  // The same state as advance() gives, for a readout: it leaves alone whatever advance()
  // keeps from one call to the next (the cascade's lookahead along a run of equal steps),
  // so readouts between steps cost a product, not a broken run.
  virtual void read_out(const CascadeModel& model, std::uint64_t revision, double h,
                        const CascadeState& from, CascadeState& to) {
    advance(model, revision, h, from, to);
  }
  // The axes of agents in R^d: one state per axis under the same model (the team's
  // system is the Kronecker product with I_d), so per-configuration work is done once and
  // applied to every axis. With one axis these are advance() and read_out().
  virtual void advance_axes(const CascadeModel& model, std::uint64_t revision, double h,
                            const std::vector<CascadeState>& from, std::vector<CascadeState>& to);
  virtual void read_out_axes(const CascadeModel& model, std::uint64_t revision, double h,
                             const std::vector<CascadeState>& from, std::vector<CascadeState>& to);
  virtual std::string_view name() const = 0;
};

// exp(h M) of the joint matrix, cached by matrix content and step, so a configuration
// that recurs (a DoS window that ends, a mode that returns) reuses its exponentials.
// A configuration of more than kMaxDenseStates states is refused (core::InputError at
// "--propagation dense") before its matrix is formed.
inline constexpr int kMaxDenseStates = 4096;
std::unique_ptr<Propagator> make_dense_propagator(std::size_t cache_bytes = std::size_t{1} << 30);

// exp(h M) z by a Taylor series on the structured cascade (no matrix is assembled,
// blocks in parallel over `execution`'s threads), the plan computed once per
// configuration and step.
std::unique_ptr<Propagator> make_sparse_propagator(ExecutionSettings execution = {});

// Keeps the plant -> blocks cascade: per (configuration, step) one expm action on
// [I; 0] and small per-block exponentials; per step plant and block products only.
std::unique_ptr<Propagator> make_cascade_propagator(std::size_t cache_bytes = std::size_t{2} << 30);

// automatic: per configuration, the cascade where its dense per-step products are fewer
// than the Taylor series' (never above kCascadeLimit states), sparse otherwise.
enum class PropagationMethod { automatic, dense, sparse, cascade };
// By the names users write: "auto", "dense", "sparse", "cascade"; nullopt otherwise.
inline std::optional<PropagationMethod> propagation_method(std::string_view name) {
  if (name == "auto") return PropagationMethod::automatic;
  if (name == "dense") return PropagationMethod::dense;
  if (name == "sparse") return PropagationMethod::sparse;
  if (name == "cascade") return PropagationMethod::cascade;
  return std::nullopt;
}
inline constexpr int kCascadeLimit = 400;
// The propagator of `method`, advancing long event-free intervals in pieces
// (make_piecewise).
std::unique_ptr<Propagator> make_propagator(PropagationMethod method,
                                            ExecutionSettings execution = {});

// `inner`, with a step of ||h M||_1 above kPieceNorm taken as the fewest equal pieces
// within it: a quiet interval of any length (1e6 s of consensus) is advanced by steps
// every method takes accurately (rounding then grows with the pieces, as u ||h M||_1:
// about 1e-10 relative over 1e6 s at ||M||_1 = 4). A step that would need more than
// kMaxPieces pieces (a system far too stiff for its events: ||M||_1 ~ 1e12 over 0.1 s)
// throws PropagationError, whatever the method.
inline constexpr double kPieceNorm = 100;
inline constexpr double kMaxPieces = 1e7;
std::unique_ptr<Propagator> make_piecewise(std::unique_ptr<Propagator> inner);

}  // namespace rescue::core
