// End-to-end simulation benchmarks (load the scenario file, run, summarise).
// Compare with the Python reference on the same machine: bench/paper/README.md.
#include <benchmark/benchmark.h>

#include "experiments/run/run.hpp"

namespace {

void run_file(benchmark::State& state, const char* name) {
  const std::string path = std::string(RESCUE_SOURCE_DIR) + "/experiments/paper/" + name;
  for (auto _ : state) {
    const auto sc = rescue::experiments::load_scenario(path);
    auto summary = rescue::experiments::run_scenario(sc);
    benchmark::DoNotOptimize(summary);
  }
}

void BM_Example1Free(benchmark::State& s) {
  run_file(s, "example1_free.json");
}
void BM_Example1(benchmark::State& s) {
  run_file(s, "example1.json");
}
void BM_Example1DpMsr(benchmark::State& s) {
  run_file(s, "example1_dpmsr.json");
}
void BM_Example2(benchmark::State& s) {
  run_file(s, "example2.json");
}

}  // namespace

BENCHMARK(BM_Example1Free)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Example1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Example1DpMsr)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Example2)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_MAIN();
