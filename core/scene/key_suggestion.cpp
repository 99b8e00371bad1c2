#include "scene/key_suggestion.h"

#include <algorithm>
#include <vector>

namespace cgw::scene_io {

namespace {
constexpr std::size_t kMinTypoEdits = 2;         // short words: up to two slips
constexpr std::size_t kCharsPerAllowedEdit = 3;  // long words: one slip per three characters

std::size_t allowed_edits(std::size_t length) {
  return std::max(kMinTypoEdits, length / kCharsPerAllowedEdit);
}

std::size_t length_difference(std::string_view a, std::string_view b) {
  return a.size() > b.size() ? a.size() - b.size() : b.size() - a.size();
}
}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Three rolling rows of the dynamic-programming table: the transposition step looks two back.
  std::vector<std::size_t> before(b.size() + 1), previous(b.size() + 1), current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = a[i - 1] == b[j - 1] ? 0 : 1;
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + substitution});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        current[j] = std::min(current[j], before[j - 2] + 1);
      }
    }
    std::swap(before, previous);
    std::swap(previous, current);
  }
  return previous[b.size()];
}

std::optional<std::string_view> closest_word(std::string_view word,
                                             std::span<const std::string_view> valid) {
  std::optional<std::string_view> best;
  std::size_t best_distance = 0;
  for (const std::string_view candidate : valid) {
    if (word.empty() || candidate.empty()) continue;
    const std::size_t limit = std::min({allowed_edits(std::max(word.size(), candidate.size())),
                                        word.size() - 1, candidate.size() - 1});
    // The distance is at least the length difference; skipping early keeps a huge key cheap.
    if (length_difference(word, candidate) > limit) continue;
    const std::size_t distance = edit_distance(word, candidate);
    if (distance <= limit && (!best || distance < best_distance)) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

}  // namespace cgw::scene_io
