#include "api/key_suggestion.h"

#include <algorithm>

namespace slopesph::api {

namespace {

// Levenshtein distance, two rows.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> previous(b.size() + 1), current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

}  // namespace

std::optional<std::string> suggest_key(const std::string& unknown,
                                       const std::vector<std::string>& known) {
  for (const std::string& key : known)
    if (key.size() > unknown.size() && key.rfind(unknown + "_", 0) == 0) return key;
  // A third of the letters off at most, and never more than 3: beyond that it is a guess.
  const std::size_t allowed =
      std::min<std::size_t>(3, std::max<std::size_t>(1, unknown.size() / 3));
  std::optional<std::string> best;
  std::size_t best_distance = allowed + 1;
  for (const std::string& key : known) {
    const std::size_t distance = edit_distance(unknown, key);
    if (distance < best_distance) {
      best = key;
      best_distance = distance;
    }
  }
  return best;
}

}  // namespace slopesph::api
