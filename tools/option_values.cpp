#include "tools/option_values.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <system_error>

namespace rescue::tools {
namespace {

std::string in_quotes(const std::string& s) {
  return "\"" + s + "\"";
}

// The value of a whole decimal integer text, or why it is not one. `T` is std::int64_t
// or std::uint64_t: narrower options are then checked by CLI11's own conversion.
template <class T>
std::string read_integer(const std::string& text, T& value) {
  const bool is_signed = std::is_signed_v<T>;
  const std::string expected =
      is_signed ? "expected a decimal integer" : "expected a non-negative decimal integer";
  const char* first = text.data();
  const char* last = first + text.size();
  const bool digits_only =
      !text.empty() && text.find_first_not_of("0123456789", is_signed && text[0] == '-' ? 1 : 0) ==
                           std::string::npos;
  if (!digits_only || text == "-") return expected + ", got " + in_quotes(text);
  const auto [end, ec] = std::from_chars(first, last, value);
  if (ec == std::errc::result_out_of_range || end != last)
    return expected + " in " + std::to_string(std::numeric_limits<T>::min()) + ".." +
           std::to_string(std::numeric_limits<T>::max()) + ", got " + text;
  return "";
}

// Rewrites the text as the plain decimal CLI11's base-0 strtoull/strtoll reads as meant
// ("010" would be octal 8).
template <class T>
CLI::Validator integer_reading() {
  return CLI::Validator(
      [](std::string& text) {
        T value{};
        std::string problem = read_integer(text, value);
        if (problem.empty()) text = std::to_string(value);
        return problem;
      },
      "");
}

CLI::Validator finite_reading() {
  return CLI::Validator(
      [](std::string& text) {
        double value = 0;
        const char* last = text.data() + text.size();
        const auto [end, ec] = std::from_chars(text.data(), last, value);
        if (text.empty() || ec != std::errc() || end != last || !std::isfinite(value))
          return "expected a finite decimal number, got " + in_quotes(text);
        return std::string();
      },
      "");
}

void harden(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    if (option->get_delimiter() != '\0')
      throw std::logic_error(option->get_name() +
                             ": declared with a CLI11 delimiter, which drops empty items; use "
                             "add_id_list_option");
    const std::string type = option->get_type_name();
    const std::string base = type.substr(0, type.find(':'));  // before validators' names
    if (base == "INT") option->transform(integer_reading<std::int64_t>());
    if (base == "UINT") option->transform(integer_reading<std::uint64_t>());
    if (base == "FLOAT") option->transform(finite_reading());
  }
  for (CLI::App* sub : app.get_subcommands(std::function<bool(CLI::App*)>{})) harden(*sub);
}

// The agent ids of "0,3,7", or why the text is not such a list.
std::string read_id_list(const std::string& text, std::vector<int>& ids) {
  ids.clear();
  if (text.empty()) return "expected a comma-separated list of agent ids, got \"\"";
  std::size_t start = 0;
  for (int item = 1;; ++item) {
    const std::size_t comma = text.find(',', start);
    const std::string piece =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    std::int64_t id = 0;
    if (!read_integer(piece, id).empty() || id < std::numeric_limits<int>::min() ||
        id > std::numeric_limits<int>::max())
      return "expected an agent id at item " + std::to_string(item) + " of " + in_quotes(text) +
             ", got " + in_quotes(piece);
    ids.push_back(static_cast<int>(id));
    if (comma == std::string::npos) return "";
    start = comma + 1;
  }
}

}  // namespace

void read_values_strictly(CLI::App& app) {
  harden(app);
}

CLI::Option* add_id_list_option(CLI::App& cmd, const std::string& name, std::vector<int>& ids,
                                const std::string& help) {
  auto* option = cmd.add_option_function<std::string>(
      name, [&ids](const std::string& text) { read_id_list(text, ids); }, help);
  option->type_name("ID,ID,...");
  option->check(CLI::Validator(
      [](std::string& text) {
        std::vector<int> ids;
        return read_id_list(text, ids);
      },
      ""));
  return option;
}

}  // namespace rescue::tools
