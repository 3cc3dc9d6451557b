#pragma once
/// @file edit_distance.h
/// "Did you mean …?" for every message that names a word the program does not know (a subcommand, a
/// crowd attribute): one Levenshtein distance for all of them.

#include <cstddef>
#include <string_view>

namespace cosim {

/// The Levenshtein distance between `a` and `b`: the fewest single-character insertions, deletions and
/// substitutions that turn one into the other. Case-sensitive.
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace cosim
