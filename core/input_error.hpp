#pragma once
// Bad user input: names the file, the location inside it (a JSON path such as
// network.modes[1].edges[3], or a matrix entry) and what was expected.
// The command line prints what() on one line and exits with status 2.
#include <stdexcept>
#include <string>

namespace rescue::core {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string where, std::string expected)
      : std::runtime_error(compose(file, where, expected)),
        file_(std::move(file)),
        where_(std::move(where)) {}
  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }

 private:
  static std::string compose(const std::string& file, const std::string& where,
                             const std::string& expected) {
    std::string s = file.empty() ? std::string("<input>") : file;
    if (!where.empty()) s += ": " + where;
    return s + ": " + expected;
  }
  std::string file_, where_;
};

}  // namespace rescue::core
