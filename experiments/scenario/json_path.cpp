#include "experiments/scenario/json_path.hpp"

#include <charconv>
#include <stdexcept>

namespace rescue::experiments {
namespace {

using nlohmann::ordered_json;

std::string prefix(const std::vector<JsonPath::Step>& steps, std::size_t n) {
  std::string s;
  for (std::size_t k = 0; k < n; ++k) {
    if (const auto* key = std::get_if<std::string>(&steps[k]))
      s.append(s.empty() ? "" : ".").append(*key);
    else
      s.append("[").append(std::to_string(std::get<std::size_t>(steps[k]))).append("]");
  }
  return s.empty() ? "the top level" : s;
}

std::string keys_of(const ordered_json& object) {
  std::string s;
  for (const auto& [k, v] : object.items()) s.append(s.empty() ? "" : ", ").append(k);
  return s.empty() ? "none" : s;
}

const char* type_of(const ordered_json& v) {
  if (v.is_object()) return "an object";
  if (v.is_array()) return "an array";
  if (v.is_string()) return "a string";
  if (v.is_number()) return "a number";
  if (v.is_boolean()) return "a boolean";
  return "null";
}

// One step down from `at` (the value at steps[0..k)), or throws naming what is there.
template <typename Json>
Json* step(Json* at, const std::vector<JsonPath::Step>& steps, std::size_t k) {
  const std::string where = prefix(steps, k);
  if (const auto* key = std::get_if<std::string>(&steps[k])) {
    if (at->is_array())
      throw std::invalid_argument(where + " is an array: index it as " + where + "[k], not ." +
                                  *key);
    if (!at->is_object())
      throw std::invalid_argument(where + " is " + type_of(*at) + ", not an object with key \"" +
                                  *key + "\"");
    auto it = at->find(*key);
    if (it == at->end())
      throw std::invalid_argument(where + " has no key \"" + *key + "\" (keys: " + keys_of(*at) +
                                  ")");
    return &*it;
  }
  const std::size_t index = std::get<std::size_t>(steps[k]);
  if (!at->is_array())
    throw std::invalid_argument(where + " is " + type_of(*at) + ", not an array");
  if (index >= at->size())
    throw std::invalid_argument(where + " has " + std::to_string(at->size()) +
                                " elements, no index " + std::to_string(index));
  return &(*at)[index];
}

}  // namespace

JsonPath JsonPath::parse(const std::string& text) {
  JsonPath p;
  p.text_ = text;
  std::size_t k = 0;
  const auto bad = [&](const std::string& what) {
    throw std::invalid_argument("bad path \"" + text + "\": " + what +
                                " (expected keys separated by '.', each optionally followed by "
                                "[index], e.g. network.modes[1].edges)");
  };
  while (true) {
    const std::size_t end = text.find_first_of(".[]", k);
    const std::string key = text.substr(k, end == std::string::npos ? std::string::npos : end - k);
    if (key.empty()) bad("empty key at character " + std::to_string(k + 1));
    p.steps_.emplace_back(key);
    k = end;
    while (k != std::string::npos && text[k] == '[') {
      const std::size_t close = text.find(']', k);
      if (close == std::string::npos) bad("unclosed '['");
      std::size_t index = 0;
      const char* first = text.data() + k + 1;
      const char* last = text.data() + close;
      const auto [ptr, ec] = std::from_chars(first, last, index);
      if (first == last || ec != std::errc() || ptr != last)
        bad("expected a non-negative integer index inside [ ]");
      p.steps_.emplace_back(index);
      k = close + 1 < text.size() ? close + 1 : std::string::npos;
    }
    if (k == std::string::npos) break;
    if (text[k] != '.') bad(std::string("unexpected '") + text[k] + "'");
    ++k;
  }
  return p;
}

const ordered_json& JsonPath::find(const ordered_json& root) const {
  const ordered_json* at = &root;
  for (std::size_t k = 0; k < steps_.size(); ++k) at = step(at, steps_, k);
  return *at;
}

ordered_json& JsonPath::find(ordered_json& root) const {
  ordered_json* at = &root;
  for (std::size_t k = 0; k < steps_.size(); ++k) at = step(at, steps_, k);
  return *at;
}

void JsonPath::set(ordered_json& root, ordered_json value) const {
  ordered_json* at = &root;
  for (std::size_t k = 0; k + 1 < steps_.size(); ++k) at = step(at, steps_, k);
  const auto* key = std::get_if<std::string>(&steps_.back());
  if (key && at->is_object()) {
    (*at)[*key] = std::move(value);
    return;
  }
  *step(at, steps_, steps_.size() - 1) = std::move(value);
}

}  // namespace rescue::experiments
