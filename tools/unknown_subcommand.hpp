#pragma once
// A word where a subcommand was expected that names none (`rescue rn`, `rescue campaign
// report`): CLI11 would say only "A subcommand is required".
#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace rescue::tools {

// After a failed parse of `app`: "unknown subcommand 'rn' (did you mean 'run'?)", naming
// the closest subcommand of the deepest command reached (or listing them all when none is
// close); none when the parse did not stop at such a word.
std::optional<std::string> unknown_subcommand(const CLI::App& app);

}  // namespace rescue::tools
