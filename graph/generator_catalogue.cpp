#include "graph/generator_catalogue.hpp"

#include "graph/generators.hpp"

namespace rescue::graph {

const std::vector<GeneratorKind>& generator_kinds() {
  using P = GeneratorParameters;
  static const std::vector<GeneratorKind> kinds = {
      {"gnp",
       "Erdos-Renyi G(n, p)",
       true,
       {"nodes", "p"},
       [](const P& q) { return erdos_renyi(q.nodes, q.p, q.seed); }},
      {"geometric",
       "Random geometric graph: n uniform points in the unit square",
       true,
       {"nodes", "radius"},
       [](const P& q) { return random_geometric(q.nodes, q.radius, q.seed); }},
      {"geometric-torus",
       "Random geometric graph on the unit torus (no boundary), radius <= 1/2",
       true,
       {"nodes", "radius"},
       [](const P& q) { return random_geometric_torus(q.nodes, q.radius, q.seed); }},
      {"regular",
       "Random k-regular graph (pairing with restarts)",
       true,
       {"nodes", "degree"},
       [](const P& q) { return random_regular(q.nodes, q.degree, q.seed); }},
      {"pa-robust",
       "Preferential attachment that is r-robust (LeBlanc et al. 2013)",
       true,
       {"nodes", "r"},
       [](const P& q) { return preferential_attachment_robust(q.nodes, q.r, q.seed); }},
      {"circulant",
       "Circulant C_n(1..k)",
       false,
       {"nodes", "k"},
       [](const P& q) { return circulant(q.nodes, q.k); }},
      {"complete",
       "Complete graph K_n",
       false,
       {"nodes"},
       [](const P& q) { return complete(q.nodes); }},
      {"bipartite",
       "Complete bipartite graph K_{a,b}",
       false,
       {"a", "b"},
       [](const P& q) { return complete_bipartite(q.a, q.b); }},
      {"path", "Path P_n", false, {"nodes"}, [](const P& q) { return path(q.nodes); }},
      {"cycle", "Cycle C_n", false, {"nodes"}, [](const P& q) { return cycle(q.nodes); }},
      {"star",
       "Star on n vertices (centre 0)",
       false,
       {"nodes"},
       [](const P& q) { return star(q.nodes); }},
      {"leblanc-fig6",
       "The 14-node graph of LeBlanc et al. 2013, Fig. 6",
       false,
       {},
       [](const P&) { return leblanc2013_fig6(); }},
  };
  return kinds;
}

const GeneratorKind* find_generator(const std::string& name) {
  for (const auto& k : generator_kinds())
    if (k.name == name) return &k;
  return nullptr;
}

}  // namespace rescue::graph
