#pragma once
// Dotted paths into a scenario's JSON, as campaign files spell them:
// `network.dos.bernoulli.p`, `network.modes[1].edges`, `attacks[0].signal.slope`.
// A path is keys separated by '.', each key optionally followed by array indices `[k]`.
// Keys cannot contain '.', '[' or ']'.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <variant>
#include <vector>

namespace rescue::experiments {

class JsonPath {
 public:
  using Step = std::variant<std::string, std::size_t>;  // object key or array index

  // Throws std::invalid_argument with what is wrong (the caller adds file and location).
  static JsonPath parse(const std::string& text);

  const std::string& text() const { return text_; }
  const std::vector<Step>& steps() const { return steps_; }

  // The value at this path, or throws std::invalid_argument naming the first step that
  // does not exist (and what is there instead).
  const nlohmann::ordered_json& find(const nlohmann::ordered_json& root) const;
  nlohmann::ordered_json& find(nlohmann::ordered_json& root) const;

  // Sets the value at this path: every step but the last must exist; the last may be a
  // new key of an existing object (not a new array element).
  void set(nlohmann::ordered_json& root, nlohmann::ordered_json value) const;

 private:
  std::string text_;
  std::vector<Step> steps_;
};

}  // namespace rescue::experiments
