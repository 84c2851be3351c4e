#include "graph/io_rules.hpp"

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <limits>
#include <optional>

#include "core/input_error.hpp"

namespace rescue::graph {
using core::InputError;

void check_node_count(long long nodes, const std::string& file, const std::string& where) {
  if (nodes < 0) throw InputError(file, where, "expected a non-negative node count");
  if (nodes > kMaxGraphNodes)
    throw InputError(file, where,
                     "too many nodes (limit " + std::to_string(kMaxGraphNodes) + "), got " +
                         std::to_string(nodes));
}

void check_edge_count(std::size_t before, const std::string& file, const std::string& where) {
  if (before >= kMaxGraphEdges)
    throw InputError(file, where, "too many edges (limit " + std::to_string(kMaxGraphEdges) + ")");
}

EdgeCollector::EdgeCollector(std::string file, Namer where_of)
    : file_(std::move(file)), where_of_(std::move(where_of)) {}

void EdgeCollector::check_range(std::size_t k) const {
  const auto [i, j] = edges_[k];
  if (nodes_ >= 0 && (i >= nodes_ || j >= nodes_))
    throw InputError(file_, where_of_(k),
                     "vertex id out of range: expected 0 <= id < " + std::to_string(nodes_) +
                         ", got [" + std::to_string(i) + ", " + std::to_string(j) + "]");
}

void EdgeCollector::set_nodes(long long nodes) {
  nodes_ = nodes;
  for (std::size_t k = 0; k < edges_.size(); ++k) check_range(k);
}

std::uint64_t EdgeCollector::key(std::size_t k) const {  // edges are stored with i < j
  return static_cast<std::uint64_t>(edges_[k].i) << 32 | static_cast<std::uint32_t>(edges_[k].j);
}

namespace {
// Fibonacci hashing (Knuth, TAOCP vol. 3, 6.4): the top bits of key * 2^64/phi.
std::size_t slot_of(std::uint64_t key, std::size_t slots) {
  const int bits = std::countr_zero(slots);
  return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> (64 - bits));
}
}  // namespace

void EdgeCollector::grow() {
  std::vector<std::uint32_t> old = std::move(slots_);
  slots_.assign(std::max<std::size_t>(64, old.size() * 2), 0);
  for (const std::uint32_t e : old)
    if (e) slots_[find(key(e - 1))] = e;
}

std::size_t EdgeCollector::find(std::uint64_t h) const {
  std::size_t s = slot_of(h, slots_.size());
  while (slots_[s] && key(slots_[s] - 1) != h) s = (s + 1) & (slots_.size() - 1);
  return s;
}

bool EdgeCollector::has(long long i, long long j) const {
  if (slots_.empty() || i < 0 || j < 0 || i > kMaxGraphNodes || j > kMaxGraphNodes) return false;
  const core::Edge e(static_cast<int>(i), static_cast<int>(j));
  return slots_[find(static_cast<std::uint64_t>(e.i) << 32 | static_cast<std::uint32_t>(e.j))] != 0;
}

void EdgeCollector::add(long long i, long long j) {
  const std::size_t k = edges_.size();
  const long long limit = nodes_ >= 0 ? nodes_ : kMaxGraphNodes;
  if (i < 0 || j < 0 || i >= limit || j >= limit)
    throw InputError(file_, where_of_(k),
                     "vertex id out of range: expected 0 <= id < " + std::to_string(limit) +
                         (nodes_ >= 0 ? "" : " (the node limit)") + ", got [" + std::to_string(i) +
                         ", " + std::to_string(j) + "]");
  if (i == j) throw InputError(file_, where_of_(k), "self-loop at vertex " + std::to_string(i));
  check_edge_count(k, file_, where_of_(k));
  edges_.emplace_back(static_cast<int>(i), static_cast<int>(j));
  if (2 * (k + 1) > slots_.size()) grow();  // load at most 1/2
  const std::size_t s = find(key(k));
  if (slots_[s]) {
    const std::size_t first = slots_[s] - 1;
    const core::Edge e = edges_.back();
    edges_.pop_back();  // where_of(k) names the edge being added
    const std::string at = where_of_(k);
    throw InputError(file_, at,
                     "repeated edge [" + std::to_string(e.i) + ", " + std::to_string(e.j) +
                         "] (first at " + where_of_(first) + ")");
  }
  slots_[s] = static_cast<std::uint32_t>(k + 1);
}

Graph EdgeCollector::finish(const std::vector<int>* vertex) {
  Graph g{static_cast<int>(std::max(0LL, nodes_)), std::move(edges_)};
  edges_.clear();
  slots_.clear();
  slots_.shrink_to_fit();
  if (vertex)
    for (auto& e : g.edges) e = core::Edge((*vertex)[e.i], (*vertex)[e.j]);
  std::sort(g.edges.begin(), g.edges.end());
  return g;
}

namespace detail {
namespace {

// k for "k" or "nk" with k a decimal without leading zeros; nothing otherwise.
std::optional<long long> numeric_id(const std::string& id) {
  std::string digits = id;
  if (!digits.empty() && digits[0] == 'n') digits.erase(0, 1);
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  if (digits.size() > 1 && digits[0] == '0') return std::nullopt;
  // A decimal of any length is a number: one too large to hold is out of range.
  return digits.size() > 12 ? std::numeric_limits<long long>::max() : std::stoll(digits);
}

std::string quoted(const std::string& id) {
  return "node \"" + id + "\"";
}

}  // namespace

std::vector<int> vertex_numbers(const std::vector<std::string>& declared, const std::string& file) {
  const auto n = static_cast<long long>(declared.size());
  std::size_t numeric = 0;
  for (const auto& id : declared) numeric += numeric_id(id).has_value();
  if (numeric != 0 && numeric != declared.size()) {
    const auto first = [&](bool is_number) {
      return *std::find_if(declared.begin(), declared.end(), [&](const std::string& id) {
        return numeric_id(id).has_value() == is_number;
      });
    };
    throw InputError(file, quoted(first(false)),
                     "a name among numeric node ids (such as \"" + first(true) +
                         "\"): expected all numeric ids 0..N-1, or all names, numbered "
                         "in declaration order");
  }
  std::vector<int> vertex(declared.size());
  std::vector<const std::string*> holder(declared.size(), nullptr);
  for (std::size_t k = 0; k < declared.size(); ++k) {
    const std::string& id = declared[k];
    const long long v = numeric ? *numeric_id(id) : static_cast<long long>(k);
    if (v >= n)
      throw InputError(file, quoted(id),
                       "numeric node id " + id + " out of range: the " + std::to_string(n) +
                           " nodes must be numbered exactly 0.." + std::to_string(n - 1));
    if (holder[v])
      throw InputError(
          file, quoted(id),
          "node id " + std::to_string(v) + " given twice (also as \"" + *holder[v] + "\")");
    holder[v] = &id;
    vertex[k] = static_cast<int>(v);
  }
  return vertex;
}

void check_unit_weight(const std::string& weight, const std::string& file,
                       const std::string& where) {
  char* end = nullptr;
  const double w = std::strtod(weight.c_str(), &end);
  const bool decimal = weight.find_first_not_of("0123456789+-.eE \t\n\r") == std::string::npos;
  const bool blank_tail = end && std::string(end).find_first_not_of(" \t\n\r") == std::string::npos;
  if (weight.empty() || !decimal || end == weight.c_str() || !blank_tail || w != 1.0)
    throw InputError(file, where,
                     "edge weight \"" + weight +
                         "\" cannot be represented: graphs here are unweighted, so a "
                         "weight must be 1 or absent");
}

}  // namespace detail
}  // namespace rescue::graph
