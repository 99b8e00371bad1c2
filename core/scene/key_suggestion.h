// "Did you mean ...?" for misspelt keys and names: the closest valid spelling by edit distance.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

namespace cgw::scene_io {

// Optimal string alignment distance (Levenshtein plus transposition of neighbours, so "fvoy" is
// one step from "fovy"); Damerau, "A technique for computer detection and correction of spelling
// errors", CACM 1964.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The valid word closest to `word`, if it is close enough to be a plausible typo: at most
// max(2, length / 3) edits, and fewer edits than either word has characters (so "x" does not
// suggest "up"). Ties go to the earlier word in `valid`.
std::optional<std::string_view> closest_word(std::string_view word,
                                             std::span<const std::string_view> valid);

}  // namespace cgw::scene_io
