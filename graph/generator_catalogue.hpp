#pragma once
// Every generator of generators.hpp by name, with the parameters it takes: the one
// list `rescue graph generate KIND` and `rescue.graph.generate(kind, ...)` (Python)
// are built from, so both offer the same families with the same meaning.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "graph/graph.hpp"

namespace rescue::graph {

struct GeneratorParameters {
  int nodes = 0, degree = 0, k = 0, a = 0, b = 0, r = 0;
  double p = 0, radius = 0;
  std::uint64_t seed = 0;
};

struct GeneratorKind {
  std::string name, help;
  bool seeded = false;              // false: deterministic, the seed is ignored
  std::vector<std::string> params;  // required, among nodes p radius degree k a b r
  std::function<Graph(const GeneratorParameters&)> make;  // throws std::invalid_argument
};

const std::vector<GeneratorKind>& generator_kinds();
// Null when no generator has that name.
const GeneratorKind* find_generator(const std::string& name);

}  // namespace rescue::graph
