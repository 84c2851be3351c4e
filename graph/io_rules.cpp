#include "graph/io_rules.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <optional>

#include "core/input_error.hpp"

namespace rescue::graph::detail {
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

std::map<std::string, int> number_nodes(const std::vector<std::string>& declared,
                                        const std::string& file) {
  const auto n = static_cast<long long>(declared.size());
  std::map<std::string, int> vertex;
  std::size_t numeric = 0;
  for (const auto& id : declared) numeric += numeric_id(id).has_value();
  if (numeric != 0 && numeric != declared.size()) {
    const auto first = [&](bool is_number) {
      return *std::find_if(declared.begin(), declared.end(), [&](const std::string& id) {
        return numeric_id(id).has_value() == is_number;
      });
    };
    throw core::InputError(file, quoted(first(false)),
                           "a name among numeric node ids (such as \"" + first(true) +
                               "\"): expected all numeric ids 0..N-1, or all names, numbered "
                               "in declaration order");
  }
  std::vector<std::string> holder(declared.size());
  for (std::size_t k = 0; k < declared.size(); ++k) {
    const std::string& id = declared[k];
    const long long v = numeric ? *numeric_id(id) : static_cast<long long>(k);
    if (v >= n)
      throw core::InputError(file, quoted(id),
                             "numeric node id " + id + " out of range: the " + std::to_string(n) +
                                 " nodes must be numbered exactly 0.." + std::to_string(n - 1));
    if (!holder[v].empty())
      throw core::InputError(
          file, quoted(id),
          "node id " + std::to_string(v) + " given twice (also as \"" + holder[v] + "\")");
    if (!vertex.emplace(id, static_cast<int>(v)).second)
      throw core::InputError(file, quoted(id), "node declared twice");
    holder[v] = id;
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
    throw core::InputError(file, where,
                           "edge weight \"" + weight +
                               "\" cannot be represented: graphs here are unweighted, so a "
                               "weight must be 1 or absent");
}

}  // namespace rescue::graph::detail
