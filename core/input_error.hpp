#pragma once
// Bad user input: names the file, the location inside it (a JSON path such as
// network.modes[1].edges[3], or a matrix entry) and what was expected.
// The command line prints what() on one line and exits with status 2, so control
// characters that came from the input (a JSON key "a\nb") are shown escaped.
#include <cstdio>
#include <stdexcept>
#include <string>

namespace rescue::core {

// The "file" of an InputError about a command-line option (the place is the option).
inline constexpr const char* kCommandLine = "command line";

// How a front end names its arguments in errors: the command line's options ("command
// line", "--time-limit") or a Python function's keywords ("rescue.pe", "time_limit").
struct ArgumentNames {
  std::string source = kCommandLine;
  bool keywords = false;
  std::string operator()(const std::string& option) const {  // option as the CLI spells it
    if (!keywords) return "--" + option;
    std::string keyword = option;
    for (char& c : keyword)
      if (c == '-') c = '_';
    return keyword;
  }
};

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string where, std::string expected)
      : std::runtime_error(compose(file, where, expected)),
        file_(std::move(file)),
        where_(std::move(where)),
        expected_(std::move(expected)) {}
  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }
  const std::string& expected() const { return expected_; }

 private:
  static std::string compose(const std::string& file, const std::string& where,
                             const std::string& expected) {
    std::string s = file.empty() ? std::string("<input>") : file;
    if (!where.empty()) s += ": " + where;
    return one_line(s + ": " + expected);
  }
  static std::string one_line(const std::string& s) {
    std::string out;
    out.reserve(s.size());
    for (const char c : s) {
      const auto u = static_cast<unsigned char>(c);
      if (u >= 0x20 && u != 0x7f) {
        out += c;
        continue;
      }
      char esc[5];
      std::snprintf(esc, sizeof esc, "\\x%02x", u);
      out += c == '\n' ? "\\n" : c == '\t' ? "\\t" : c == '\r' ? "\\r" : esc;
    }
    return out;
  }
  std::string file_, where_, expected_;
};

// Valid but suspicious input (docs/scenario.md, "Warnings"): the run goes ahead, and the
// front end shows what() as "warning: FILE: WHERE: MESSAGE", placed as an InputError is.
struct InputWarning {
  std::string file, where, message;
  std::string what() const { return InputError(file, where, message).what(); }
  bool operator==(const InputWarning&) const = default;
};

}  // namespace rescue::core
