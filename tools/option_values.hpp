#pragma once
// How the command line reads option values: whole, in decimal, nothing guessed.
// CLI11 reads numbers with strtoull/strtoll/strtold, so on its own "-1" becomes
// 2^64-1 for an unsigned option, 18446744073709551616 saturates, "010" is octal 8,
// "nan" and "inf" pass every range check; and its list delimiter drops empty items
// ("1,,3" is [1, 3], "" is [0]). These functions are the one place that refuses that.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace rescue::tools {

// Gives every numeric option of `app` and its subcommands (by CLI11's type name: INT,
// UINT, FLOAT) a strict reading: an integer is decimal digits (a '-' first for a signed
// one) within 64 bits, a floating value a finite decimal number. Anything else is a
// CLI11 ValidationError naming the option, one line. Call once, after every option is
// declared. Throws std::logic_error for an option declared with a CLI11 delimiter (use
// add_id_list_option), so no list can drop empty items again.
void read_values_strictly(CLI::App& app);

// An option taking a comma-separated list of agent ids ("0,3,7"): each a decimal int,
// none empty, the list not empty. Sets `ids` when given.
CLI::Option* add_id_list_option(CLI::App& cmd, const std::string& name, std::vector<int>& ids,
                                const std::string& help);

}  // namespace rescue::tools
