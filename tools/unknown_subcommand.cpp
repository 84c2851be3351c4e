#include "tools/unknown_subcommand.hpp"

#include <vector>

#include "experiments/scenario/closest_name.hpp"

namespace rescue::tools {

std::optional<std::string> unknown_subcommand(const CLI::App& app) {
  const CLI::App* reached = &app;
  while (!reached->get_subcommands().empty()) reached = reached->get_subcommands().front();
  std::vector<std::string> names;
  for (const CLI::App* sub : reached->get_subcommands([](const CLI::App*) { return true; }))
    names.push_back(sub->get_name());
  if (names.empty()) return std::nullopt;
  for (const std::string& word : reached->remaining()) {
    if (word.empty() || word[0] == '-') continue;  // an unknown option: CLI11 names it
    if (const auto meant = experiments::closest_name(word, names))
      return "unknown subcommand '" + word + "' (did you mean '" + *meant + "'?)";
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    return "unknown subcommand '" + word + "' (expected one of: " + list + ")";
  }
  return std::nullopt;
}

}  // namespace rescue::tools
