#pragma once
// Internal to the scenario loader: the visitors of declared parameters that know JSON
// (core/parameters.hpp), each serving every layer's parameter types (the defences' and
// the signals'). From one declaration they read a file's object, write its JSON Schema
// entry, write its docs rows, list its keys, and write an example of it.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "detectors/kinds.hpp"
#include "experiments/scenario/json_reader.hpp"
#include "experiments/scenario/signal_kinds.hpp"

namespace rescue::experiments::detail {

// What the bounds of a rule stand for in the file being read, and what nested values
// need.
struct ParameterContext {
  double horizon = 0;  // seconds
  int agents = 0, dimension = 1;
  SignalContext signals;
};

// Every parameter type of every layer.
class AnyParameterVisitor : public detectors::ParameterVisitor, public SignalVisitor {};

// The keys, in declaration order.
class KeyList final : public AnyParameterVisitor {
 public:
  void number(const char* k, double&, const core::Rule&) override { keys.emplace_back(k); }
  void integer(const char* k, int&, const core::Rule&) override { keys.emplace_back(k); }
  void boolean(const char* k, bool&, const core::Rule&) override { keys.emplace_back(k); }
  void duration(const char* k, std::int64_t&, const core::Rule&) override { keys.emplace_back(k); }
  void agent_ids(const char* k, std::vector<int>&, const core::Rule&) override {
    keys.emplace_back(k);
  }
  void threshold(const char* k, detectors::Threshold&, const core::Rule&) override {
    keys.emplace_back(k);
  }
  void noise(const char* k, double&, const core::Rule&) override { keys.emplace_back(k); }
  void numbers(const char* k, std::vector<double>&, const core::Rule&, std::size_t,
               std::size_t) override {
    keys.emplace_back(k);
  }
  void signal(const char* k, core::Signal&, const core::Rule&) override { keys.emplace_back(k); }
  void signals(const char* k, std::vector<core::Signal>&, const core::Rule&, std::size_t,
               std::size_t) override {
    keys.emplace_back(k);
  }
  void samples(const char* k, core::Samples&, const core::Rule&) override { keys.emplace_back(k); }
  void zero(const char* k, std::optional<std::complex<double>>&, const core::Rule&) override {
    keys.emplace_back(k);
  }
  std::vector<std::string> keys;
};

// Reads each declared key of the object at r (allow_only first: parameters_from).
class Reader final : public AnyParameterVisitor {
 public:
  Reader(const JsonReader& r, const ParameterContext& context) : r_(r), context_(context) {}
  void number(const char* key, double& value, const core::Rule& rule) override;
  void integer(const char* key, int& value, const core::Rule& rule) override;
  void boolean(const char* key, bool& value, const core::Rule& rule) override;
  void duration(const char* key, std::int64_t& ns, const core::Rule& rule) override;
  void agent_ids(const char* key, std::vector<int>& ids, const core::Rule& rule) override;
  void threshold(const char* key, detectors::Threshold& value, const core::Rule& rule) override;
  void noise(const char* key, double& std, const core::Rule& rule) override;
  void numbers(const char* key, std::vector<double>& values, const core::Rule& rule,
               std::size_t min_count, std::size_t max_count) override;
  void signal(const char* key, core::Signal& value, const core::Rule& rule) override;
  void signals(const char* key, std::vector<core::Signal>& values, const core::Rule& rule,
               std::size_t min_count, std::size_t max_count) override;
  void samples(const char* key, core::Samples& value, const core::Rule& rule) override;
  void zero(const char* key, std::optional<std::complex<double>>& value,
            const core::Rule& rule) override;

 private:
  std::optional<JsonReader> find(const char* key, const core::Rule& rule) const;
  double checked(const JsonReader& v, const core::Rule& rule) const;
  const JsonReader& r_;
  const ParameterContext& context_;
};

// The JSON Schema "properties" and "required" of a declaration. References to the
// scenario schema's own $defs go to scenario.schema.json, to nested signals to this
// document's "signal".
class SchemaWriter final : public AnyParameterVisitor {
 public:
  void number(const char* key, double& value, const core::Rule& rule) override;
  void integer(const char* key, int& value, const core::Rule& rule) override;
  void boolean(const char* key, bool& value, const core::Rule& rule) override;
  void duration(const char* key, std::int64_t& ns, const core::Rule& rule) override;
  void agent_ids(const char* key, std::vector<int>& ids, const core::Rule& rule) override;
  void threshold(const char* key, detectors::Threshold& value, const core::Rule& rule) override;
  void noise(const char* key, double& std, const core::Rule& rule) override;
  void numbers(const char* key, std::vector<double>& values, const core::Rule& rule,
               std::size_t min_count, std::size_t max_count) override;
  void signal(const char* key, core::Signal& value, const core::Rule& rule) override;
  void signals(const char* key, std::vector<core::Signal>& values, const core::Rule& rule,
               std::size_t min_count, std::size_t max_count) override;
  void samples(const char* key, core::Samples& value, const core::Rule& rule) override;
  void zero(const char* key, std::optional<std::complex<double>>& value,
            const core::Rule& rule) override;
  nlohmann::ordered_json properties = nlohmann::ordered_json::object();
  std::vector<std::string> required;

 private:
  void add(const char* key, nlohmann::ordered_json p, const core::Rule& rule,
           const std::string& type, const std::string& fallback);
};

// One docs row per key: | key | type | unit | default | allowed | meaning |
class ReferenceWriter final : public AnyParameterVisitor {
 public:
  void number(const char* key, double& value, const core::Rule& rule) override;
  void integer(const char* key, int& value, const core::Rule& rule) override;
  void boolean(const char* key, bool& value, const core::Rule& rule) override;
  void duration(const char* key, std::int64_t& ns, const core::Rule& rule) override;
  void agent_ids(const char* key, std::vector<int>& ids, const core::Rule& rule) override;
  void threshold(const char* key, detectors::Threshold& value, const core::Rule& rule) override;
  void noise(const char* key, double& std, const core::Rule& rule) override;
  void numbers(const char* key, std::vector<double>& values, const core::Rule& rule,
               std::size_t min_count, std::size_t max_count) override;
  void signal(const char* key, core::Signal& value, const core::Rule& rule) override;
  void signals(const char* key, std::vector<core::Signal>& values, const core::Rule& rule,
               std::size_t min_count, std::size_t max_count) override;
  void samples(const char* key, core::Samples& value, const core::Rule& rule) override;
  void zero(const char* key, std::optional<std::complex<double>>& value,
            const core::Rule& rule) override;
  // The rows (with the table's header), or "" for a kind without keys.
  std::string table() const;
  // The keys in short: `slope`, `offset` (0).
  std::string keys;

 private:
  void row(const char* key, const std::string& type, const core::Rule& rule,
           const std::string& fallback, const std::string& allowed);
  std::string rows_;
};

// The required keys at their Rule::example values, into an object.
class Examples final : public AnyParameterVisitor {
 public:
  explicit Examples(nlohmann::ordered_json& object) : j_(object) {}
  void number(const char* k, double&, const core::Rule& r) override { put(k, r); }
  void integer(const char* k, int&, const core::Rule& r) override { put(k, r); }
  void boolean(const char* k, bool&, const core::Rule& r) override { put(k, r); }
  void duration(const char* k, std::int64_t&, const core::Rule& r) override { put(k, r); }
  void agent_ids(const char* k, std::vector<int>&, const core::Rule& r) override { put(k, r); }
  void threshold(const char* k, detectors::Threshold&, const core::Rule& r) override { put(k, r); }
  void noise(const char* k, double&, const core::Rule& r) override { put(k, r); }
  void numbers(const char* k, std::vector<double>&, const core::Rule& r, std::size_t,
               std::size_t) override {
    put(k, r);
  }
  void signal(const char* k, core::Signal&, const core::Rule& r) override { put(k, r); }
  void signals(const char* k, std::vector<core::Signal>&, const core::Rule& r, std::size_t,
               std::size_t) override {
    put(k, r);
  }
  void samples(const char* k, core::Samples&, const core::Rule& r) override { put(k, r); }
  void zero(const char* k, std::optional<std::complex<double>>&, const core::Rule& r) override {
    put(k, r);
  }

 private:
  void put(const char* key, const core::Rule& rule);
  nlohmann::ordered_json& j_;
};

// Reads a declaration's keys from the object at r, refusing any other key than those and
// `also_allowed` ("kind").
template <class Parameters>
void read_declared(const JsonReader& r, Parameters& parameters, const ParameterContext& context,
                   std::vector<std::string> also_allowed) {
  KeyList keys;
  parameters.describe(keys);
  also_allowed.insert(also_allowed.end(), keys.keys.begin(), keys.keys.end());
  r.allow_only(also_allowed);
  Reader reader(r, context);
  parameters.describe(reader);
}

// A oneOf branch of a discriminated object: {"kind": const name} and the declared keys.
template <class Parameters>
nlohmann::ordered_json schema_branch(Parameters& parameters, const std::string& kind,
                                     const std::string& title, const std::string& description) {
  SchemaWriter w;
  parameters.describe(w);
  nlohmann::ordered_json properties = {{"kind", {{"const", kind}, {"description", description}}}};
  for (auto& [key, value] : w.properties.items()) properties[key] = value;
  nlohmann::ordered_json required = nlohmann::ordered_json::array({"kind"});
  for (const auto& key : w.required) required.push_back(key);
  return {{"title", title},
          {"properties", std::move(properties)},
          {"required", std::move(required)},
          {"additionalProperties", false}};
}

// 1e12 rather than 1e+12; 0.01 as 0.01.
std::string number_text(double x);
// The first letter upper case.
std::string capitalised(std::string s);

}  // namespace rescue::experiments::detail
