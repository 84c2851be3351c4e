#include "experiments/scenario/json_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "core/input_error.hpp"
#include "experiments/scenario/closest_name.hpp"

namespace rescue::experiments {
namespace {

using nlohmann::json;

// Builds the document as nlohmann's own DOM parser does, refusing duplicate keys and
// over-deep values as it goes and knowing the JSON path of the value being parsed (for
// messages). Not json::parse with a callback: nlohmann 3.11's callback parser scans the
// enclosing container after every object it closes (json_sax_dom_callback_parser::
// end_object), which makes a list of 10^6 objects quadratic.
class StrictDomBuilder {
 public:
  StrictDomBuilder(json& root, std::string file) : root_(root), file_(std::move(file)) {}

  bool null() { return put(nullptr), completed(); }
  bool boolean(bool v) { return put(v), completed(); }
  bool number_integer(json::number_integer_t v) { return put(v), completed(); }
  bool number_unsigned(json::number_unsigned_t v) { return put(v), completed(); }
  bool number_float(json::number_float_t v, const std::string&) { return put(v), completed(); }
  bool string(std::string& v) { return put(std::move(v)), completed(); }
  bool binary(json::binary_t& v) { return put(json::binary(std::move(v))), completed(); }
  bool start_object(std::size_t) { return open(json::object(), false); }
  bool start_array(std::size_t) { return open(json::array(), true); }
  bool key(std::string& k) {
    auto& f = frames_.back();
    if (!f.keys.insert(k).second)
      throw core::InputError(file_, path_with(k), "duplicate key \"" + k + "\"");
    f.key = std::move(k);
    return true;
  }
  bool end_object() { return frames_.pop_back(), completed(); }
  bool end_array() { return frames_.pop_back(), completed(); }
  // Rethrown as the exception json::parse would throw (a syntax error, or a number no
  // double holds), for parse_json_text to word.
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) {
    if (const auto* p = dynamic_cast<const json::parse_error*>(&e)) throw *p;
    if (const auto* o = dynamic_cast<const json::out_of_range*>(&e)) throw *o;
    throw core::InputError(file_, path(), std::string("invalid JSON: ") + e.what());
  }

  // The JSON path of the value being parsed (where a syntax error or overflow is).
  std::string path() const { return path_with(""); }

 private:
  struct Frame {
    json* value;
    bool array;
    std::size_t index;  // array: elements completed so far
    std::string key;    // object: the key being read
    std::set<std::string> keys;
  };
  std::string path_with(const std::string& last_key) const {
    std::string p;
    for (std::size_t k = 0; k < frames_.size(); ++k) {
      const auto& f = frames_[k];
      const std::string& key = k + 1 == frames_.size() && !last_key.empty() ? last_key : f.key;
      if (f.array) {
        p += "[" + std::to_string(f.index) + "]";
      } else if (!key.empty()) {
        p += (p.empty() ? "" : ".") + key;
      }
    }
    return p;
  }
  // Stores v where the parser stands (the root, the next element, the current key's value).
  json* put(json v) {
    if (frames_.empty()) return &(root_ = std::move(v));
    Frame& f = frames_.back();
    if (f.array) {
      f.value->push_back(std::move(v));
      return &f.value->back();
    }
    return &((*f.value)[f.key] = std::move(v));
  }
  bool open(json empty, bool array) {
    if (static_cast<int>(frames_.size()) > kMaxJsonDepth)
      throw core::InputError(file_, path(),
                             "nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    json* v = put(std::move(empty));
    frames_.push_back({v, array, 0, "", {}});
    return true;
  }
  bool completed() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    return true;
  }
  json& root_;
  std::string file_;
  std::vector<Frame> frames_;
};

std::string line_column(const std::string& text, std::size_t byte) {
  std::size_t line = 1, col = 1;
  for (std::size_t k = 0; k < byte && k < text.size(); ++k) {
    if (text[k] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

std::string short_dump(const json& v) {
  std::string s = v.dump();
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

}  // namespace

std::string read_text_file(const std::string& path, std::uintmax_t max_bytes) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw core::InputError(path, "", "cannot read: not a readable regular file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw core::InputError(path, "", "cannot read: " + ec.message());
  if (size > max_bytes)
    throw core::InputError(path, "",
                           "file of " + std::to_string(size) + " bytes exceeds the limit of " +
                               std::to_string(max_bytes) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::InputError(path, "", "cannot open for reading");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

json parse_json_text(const std::string& text, const std::string& file) {
  json doc;
  StrictDomBuilder builder(doc, file);
  auto near = [&] {
    const std::string p = builder.path();
    return p.empty() ? std::string() : " (near " + p + ")";
  };
  try {
    json::sax_parse(text, &builder, json::input_format_t::json, /*strict=*/true,
                    /*ignore_comments=*/false);
    return doc;
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    auto colon = what.find("syntax error");
    throw core::InputError(
        file, line_column(text, e.byte > 0 ? e.byte - 1 : 0) + near(),
        "invalid JSON: " + (colon == std::string::npos ? what : what.substr(colon)));
  } catch (const json::out_of_range& e) {  // e.g. 1e400: a number no double can hold
    std::string what = e.what();
    auto msg = what.find(']');
    throw core::InputError(
        file, builder.path(),
        "invalid JSON: " + (msg == std::string::npos ? what : what.substr(msg + 2)) +
            " (numbers must be finite doubles)");
  } catch (const json::exception& e) {
    throw core::InputError(file, builder.path(), std::string("invalid JSON: ") + e.what());
  }
}

json read_json_file(const std::string& path, std::string* raw_text) {
  std::string text = read_text_file(path);
  json j = parse_json_text(text, path);
  if (raw_text) *raw_text = std::move(text);
  return j;
}

// ---- JsonReader ---------------------------------------------------------------

void JsonReader::fail(const std::string& expected) const {
  throw core::InputError(file_, path_.empty() ? "(top level)" : path_, expected);
}

std::string JsonReader::child(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}
std::string JsonReader::got() const {
  return ", got " + short_dump(*v_);
}

void JsonReader::expect_object() const {
  if (!v_->is_object()) fail("expected an object" + got());
}

void JsonReader::allow_only(std::initializer_list<const char*> keys) const {
  allow_only(std::vector<std::string>(keys.begin(), keys.end()));
}

void JsonReader::allow_only(const std::vector<std::string>& keys) const {
  expect_object();
  if (KeyRecording::active_) [[unlikely]]
    KeyRecording::active_->records_.push_back({file_, path_, keys});
  for (const auto& [k, v] : v_->items()) {
    if (std::find(keys.begin(), keys.end(), k) != keys.end()) continue;
    std::string list;
    for (const auto& a : keys) list += (list.empty() ? "" : ", ") + a;
    const auto meant = closest_name(k, keys);
    JsonReader(v, file_, child(k))
        .fail("unknown key \"" + k + "\" (" +
              (meant ? "did you mean \"" + *meant + "\"? " : std::string()) +
              "allowed here: " + list + ")");
  }
}

bool JsonReader::has(const char* key) const {
  return v_->is_object() && v_->contains(key);
}

JsonReader JsonReader::at(const char* key) const {
  expect_object();
  auto it = v_->find(key);
  if (it == v_->end()) fail(std::string("missing required key \"") + key + "\"");
  return JsonReader(*it, file_, child(key));
}

std::optional<JsonReader> JsonReader::find(const char* key) const {
  expect_object();
  auto it = v_->find(key);
  if (it == v_->end()) return std::nullopt;
  return JsonReader(*it, file_, child(key));
}

std::size_t JsonReader::size() const {
  if (!v_->is_array()) fail("expected an array" + got());
  return v_->size();
}

std::size_t JsonReader::size(std::size_t min, std::size_t max) const {
  const std::size_t n = size();
  if (n < min || n > max) {
    if (min == max)
      fail("expected an array of " + std::to_string(min) + " elements, got " + std::to_string(n));
    fail("expected an array of " + std::to_string(min) + " to " + std::to_string(max) +
         " elements, got " + std::to_string(n));
  }
  return n;
}

JsonReader JsonReader::operator[](std::size_t k) const {
  return JsonReader((*v_)[k], file_, path_ + "[" + std::to_string(k) + "]");
}

double JsonReader::number() const {
  if (!v_->is_number()) fail("expected a number" + got());
  const double x = v_->get<double>();
  if (!std::isfinite(x)) fail("expected a finite number" + got());
  return x;
}

double JsonReader::number(double lo, double hi) const {
  const double x = number();
  if (x < lo || x > hi) {
    std::ostringstream s;
    s << "expected a number in [" << lo << ", " << hi << "]" << got();
    fail(s.str());
  }
  return x;
}

double JsonReader::positive(double hi) const {
  const double x = number();
  if (!(x > 0) || x > hi) {
    std::ostringstream s;
    s << "expected a number > 0 and <= " << hi << got();
    fail(s.str());
  }
  return x;
}

std::int64_t JsonReader::integer(std::int64_t lo, std::int64_t hi) const {
  if (!v_->is_number_integer()) fail("expected an integer" + got());
  if (v_->is_number_unsigned() && v_->get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX))
    fail("expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi) + got());
  const std::int64_t x = v_->get<std::int64_t>();
  if (x < lo || x > hi)
    fail("expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi) + got());
  return x;
}

std::uint64_t JsonReader::seed() const {
  const char* expected =
      "expected a non-negative integer (at most 18446744073709551615), or a string of its "
      "decimal digits";
  if (v_->is_string()) {
    const std::string& text = v_->get_ref<const std::string&>();
    std::uint64_t value = 0;
    const bool digits =
        !text.empty() && (text.size() == 1 || text[0] != '0') &&
        std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (!digits || ec != std::errc() || end != text.data() + text.size()) fail(expected + got());
    return value;
  }
  if (!v_->is_number_integer() || (!v_->is_number_unsigned() && v_->get<std::int64_t>() < 0))
    fail(expected + got());
  return v_->get<std::uint64_t>();
}

std::string JsonReader::string() const {
  if (!v_->is_string()) fail("expected a string" + got());
  return v_->get<std::string>();
}

std::string JsonReader::one_of(std::initializer_list<const char*> choices) const {
  return one_of(std::vector<std::string>(choices.begin(), choices.end()));
}

std::string JsonReader::one_of(const std::vector<std::string>& choices) const {
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + ("\"" + c + "\"");
  if (!v_->is_string()) fail("expected one of " + list + got());
  const std::string s = v_->get<std::string>();
  if (std::find(choices.begin(), choices.end(), s) != choices.end()) return s;
  fail("expected one of " + list + got());
}

bool JsonReader::boolean() const {
  if (!v_->is_boolean()) fail("expected true or false" + got());
  return v_->get<bool>();
}

// ---- KeyRecording (tests only) --------------------------------------------------

thread_local KeyRecording* KeyRecording::active_ = nullptr;

KeyRecording::KeyRecording() : outer_(active_) {
  active_ = this;
}

KeyRecording::~KeyRecording() {
  active_ = outer_;
}

}  // namespace rescue::experiments
