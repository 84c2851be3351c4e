// Speed of the graph library, side by side with the Python anchors (bench/graph/README.md
// says where they come from): bench/graph/graphs.sh writes these very graphs with
// `rescue graph generate` so the anchors run on the same files.
#include <benchmark/benchmark.h>

#include <cstdlib>

#include "graph/connectivity.hpp"
#include "graph/generators.hpp"
#include "graph/io.hpp"
#include "graph/robustness.hpp"

namespace rescue::graph {
namespace {

// kappa on a connected G(1000, 8/999) (mean degree ~8); anchor: kappa_networkx.py.
void BM_VertexConnectivity_Gnp1000(benchmark::State& state) {
  const Graph g = erdos_renyi(1000, 0.008008, 2);
  int kappa = 0;
  for (auto _ : state) benchmark::DoNotOptimize(kappa = vertex_connectivity(g));
  state.counters["kappa"] = kappa;
}
BENCHMARK(BM_VertexConnectivity_Gnp1000)->Unit(benchmark::kMillisecond);

// kappa on a random 8-regular graph with N = 1000 (kappa = 8: every flow has value 8).
void BM_VertexConnectivity_Regular1000(benchmark::State& state) {
  const Graph g = random_regular(1000, 8, 1);
  int kappa = 0;
  for (auto _ : state) benchmark::DoNotOptimize(kappa = vertex_connectivity(g));
  state.counters["kappa"] = kappa;
}
BENCHMARK(BM_VertexConnectivity_Regular1000)->Unit(benchmark::kMillisecond);

void report(benchmark::State& state, const Robustness& r) {
  state.counters["r"] = r.value.value_or(-1);
  state.counters["exact"] = r.exact;
  state.counters["search_nodes"] = static_cast<double>(r.search_nodes);
}

// Exact r on sparse G(40, 0.18) (mean degree ~7); anchor: rrobust_milp.py (CBC).
void BM_RRobustness_Sparse40(benchmark::State& state) {
  const Graph g = erdos_renyi(40, 0.18, static_cast<std::uint64_t>(state.range(0)));
  Robustness r;
  for (auto _ : state) benchmark::DoNotOptimize(r = r_robustness(g));
  report(state, r);
}
BENCHMARK(BM_RRobustness_Sparse40)->DenseRange(1, 3)->Unit(benchmark::kMillisecond);

// Exact r on G(40, 0.5), seed 1; anchor: CBC, minutes.
void BM_RRobustness_Gnp40Half(benchmark::State& state) {
  const Graph g = erdos_renyi(40, 0.5, 1);
  Robustness r;
  for (auto _ : state) benchmark::DoNotOptimize(r = r_robustness(g));
  report(state, r);
}
BENCHMARK(BM_RRobustness_Gnp40Half)->Unit(benchmark::kSecond)->Iterations(1);

// Exact r on the 84-node graph of Example 2 (Adj_84, r = 2).
void BM_RRobustness_Example2(benchmark::State& state) {
  const Graph g =
      read_graph_file(std::string(RESCUE_SOURCE_DIR) + "/tests/data/reference/example2_adj84.json");
  Robustness r;
  for (auto _ : state) benchmark::DoNotOptimize(r = r_robustness(g));
  report(state, r);
}
BENCHMARK(BM_RRobustness_Example2)->Unit(benchmark::kMillisecond);

// Scans for the largest N settled within 60 s (one run each, 60 s time limit):
// G(N, 0.5), sparse G(N, 8/(N-1)) (mean degree 8; small minimum degree, and
// disconnected for large N) and random 8-regular graphs (sparse, kappa = 8).
// Run with --benchmark_filter=Scan.
void scan(benchmark::State& state, const Graph& g) {
  RobustnessOptions options;
  options.time_limit = 60;
  Robustness r;
  for (auto _ : state) benchmark::DoNotOptimize(r = r_robustness(g, options));
  report(state, r);
  state.counters["lower"] = r.lower;
  state.counters["upper"] = r.upper;
}
void BM_Scan_GnpHalf(benchmark::State& state) {
  scan(state, erdos_renyi(static_cast<int>(state.range(0)), 0.5, 1));
}
void BM_Scan_SparseGnp(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  scan(state, erdos_renyi(n, 8.0 / (n - 1), 1));
}
void BM_Scan_Regular8(benchmark::State& state) {
  scan(state, random_regular(static_cast<int>(state.range(0)), 8, 1));
}
BENCHMARK(BM_Scan_GnpHalf)->DenseRange(40, 56, 2)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_Scan_SparseGnp)
    ->RangeMultiplier(10)
    ->Range(100, 100000)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK(BM_Scan_Regular8)
    ->Arg(60)
    ->Arg(100)
    ->Arg(150)
    ->Arg(200)
    ->Arg(300)
    ->Arg(1000)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace
}  // namespace rescue::graph

BENCHMARK_MAIN();
