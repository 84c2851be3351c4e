#include "core/plant.hpp"

namespace rescue::core {

PlantLayout::PlantLayout(const Protocol& protocol, const std::vector<const AttackInput*>& attacks)
    : n_(protocol.agents) {
  dim_ = (protocol.sampled ? 3 : 2) * n_;
  for (const AttackInput* a : attacks) {
    exo_offset_.push_back(dim_);
    if (a) dim_ += a->exo.dim();
  }
}

Eigen::SparseMatrix<double> plant_matrix(const Protocol& protocol, const EdgeList& edges,
                                         const std::vector<const AttackInput*>& attacks) {
  const PlantLayout layout(protocol, attacks);
  const int n = protocol.agents;
  std::vector<bool> replaced(n, false);
  for (const AttackInput* a : attacks)
    if (a && a->mode == AttackMode::replace) replaced[a->agent] = true;

  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) t.emplace_back(layout.position(i), layout.velocity(i), 1.0);
  if (protocol.sampled) {
    for (int i = 0; i < n; ++i)
      if (!replaced[i]) t.emplace_back(layout.velocity(i), layout.held(i), 1.0);
  } else {
    for (int i = 0; i < n; ++i)
      if (!replaced[i]) t.emplace_back(layout.velocity(i), layout.velocity(i), -protocol.gamma);
    for (const Edge& e : edges) {
      for (auto [a, b] : {std::pair{e.i, e.j}, std::pair{e.j, e.i}}) {
        if (replaced[a]) continue;
        t.emplace_back(layout.velocity(a), layout.position(a), -protocol.alpha);
        t.emplace_back(layout.velocity(a), layout.position(b), protocol.alpha);
      }
    }
  }
  for (std::size_t k = 0; k < attacks.size(); ++k) {
    const AttackInput* a = attacks[k];
    if (!a) continue;
    const int w = layout.exo(static_cast<int>(k)), d = a->exo.dim();
    for (int r = 0; r < d; ++r) {
      for (int c = 0; c < d; ++c)
        if (a->exo.S(r, c) != 0) t.emplace_back(w + r, w + c, a->exo.S(r, c));
      if (a->exo.output(r) != 0) t.emplace_back(layout.velocity(a->agent), w + r, a->exo.output(r));
    }
    if (a->kp != 0) t.emplace_back(layout.velocity(a->agent), layout.position(a->agent), -a->kp);
    if (a->kv != 0) t.emplace_back(layout.velocity(a->agent), layout.velocity(a->agent), -a->kv);
  }
  Eigen::SparseMatrix<double> m(layout.dim(), layout.dim());
  m.setFromTriplets(t.begin(), t.end());  // duplicates are summed
  m.prune(0.0);
  return m;
}

}  // namespace rescue::core
