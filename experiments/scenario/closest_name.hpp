#pragma once
// The name a user probably meant: a misspelt JSON key ("horizn") or subcommand ("rn")
// against the names allowed there, for a "did you mean" in the refusal.
#include <optional>
#include <string>
#include <vector>

namespace rescue::experiments {

// Edits (insertions, deletions, substitutions, swaps of two neighbours) from a to b.
std::size_t edit_distance(const std::string& a, const std::string& b);

// The candidate closest to `word`, when it is close: at most 2 edits or a third of the
// candidate's length, and fewer edits than either word has letters (so "F" is never
// suggested for "dt"); else the only candidate that `word` (2 letters or more) begins.
// Ties go to the first in `candidates`. None when nothing is close or `word` is one.
std::optional<std::string> closest_name(const std::string& word,
                                        const std::vector<std::string>& candidates);

}  // namespace rescue::experiments
