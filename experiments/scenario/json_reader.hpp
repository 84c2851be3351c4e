#pragma once
// Strict reading of JSON input files: every value is read through a JsonReader
// that knows its file and JSON path (network.modes[1].edges[3]), so every error
// names where it is and what was expected. Unknown keys are errors.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

namespace rescue::experiments {

// Input limits (docs/scenario.md, "Input limits"): refuse before exhausting memory.
inline constexpr std::uintmax_t kMaxInputFileBytes = 64u << 20;
inline constexpr int kMaxJsonDepth = 64;

// Reads a file (size checked first) and parses it as JSON, rejecting duplicate keys
// and nesting deeper than kMaxJsonDepth. Throws core::InputError.
nlohmann::json read_json_file(const std::string& path, std::string* raw_text = nullptr);
nlohmann::json parse_json_text(const std::string& text, const std::string& file);
std::string read_text_file(const std::string& path, std::uintmax_t max_bytes = kMaxInputFileBytes);

class JsonReader {
 public:
  JsonReader(const nlohmann::json& value, std::string file, std::string path = "")
      : v_(&value), file_(std::move(file)), path_(std::move(path)) {}

  const nlohmann::json& json() const { return *v_; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }

  // Objects.
  void expect_object() const;
  void allow_only(std::initializer_list<const char*> keys) const;  // unknown key: error
  void allow_only(const std::vector<std::string>& keys) const;
  bool has(const char* key) const;
  JsonReader at(const char* key) const;  // required
  std::optional<JsonReader> find(const char* key) const;

  // Arrays.
  std::size_t size() const;  // precondition-checked: is an array
  std::size_t size(std::size_t min, std::size_t max) const;
  JsonReader operator[](std::size_t k) const;

  // Scalars (finite numbers only).
  double number() const;
  double number(double lo, double hi) const;  // closed range
  double positive(double hi) const;           // (0, hi]
  std::int64_t integer(std::int64_t lo, std::int64_t hi) const;
  // A seed, 0 to 2^64 - 1: a JSON integer, or a string of its decimal digits (as seeds are
  // written, so that readers that hold numbers as doubles, jq, keep them whole).
  std::uint64_t seed() const;
  std::string string() const;
  std::string one_of(std::initializer_list<const char*> choices) const;
  std::string one_of(const std::vector<std::string>& choices) const;
  bool boolean() const;

  [[noreturn]] void fail(const std::string& expected) const;

 private:
  std::string child(const std::string& key) const;
  std::string got() const;
  const nlohmann::json* v_;
  std::string file_, path_;
};

// ---- Test and introspection only: the keys each object allows -----------------
// tests/schema/ keeps docs/schema/*.schema.json and the loaders from drifting apart: it
// loads every repository input file with a KeyRecording alive, so that every allow_only
// call (the one place a loader states the keys an object may hold) appends the object's
// file, JSON path and allowed keys. An object read by several allow_only calls (a
// discriminated object narrowed after its "kind") is recorded once per call: the keys
// it accepts are their intersection. Off (no KeyRecording alive on the thread, always
// so outside that test), allow_only pays one thread-local pointer test.
struct AllowedKeys {
  std::string file, path;
  std::vector<std::string> keys;
};

class KeyRecording {
 public:
  KeyRecording();   // records this thread's allow_only calls (an inner recording takes over)
  ~KeyRecording();  // stops, handing back to the outer recording if any
  KeyRecording(const KeyRecording&) = delete;
  KeyRecording& operator=(const KeyRecording&) = delete;

  const std::vector<AllowedKeys>& records() const { return records_; }

 private:
  friend class JsonReader;
  static thread_local KeyRecording* active_;
  KeyRecording* outer_;
  std::vector<AllowedKeys> records_;
};

}  // namespace rescue::experiments
