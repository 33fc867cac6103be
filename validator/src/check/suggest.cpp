#include "suggest.h"

#include <algorithm>
#include <cctype>

namespace hsfanim::check {
namespace {

// Damerau-Levenshtein (optimal string alignment) in half-units, so that a
// difference only in letter case costs 1 and any other edit 2.
std::size_t distance(std::string_view a, std::string_view b) {
    const std::size_t n = a.size(), m = b.size();
    std::vector<std::size_t> prev2(m + 1), prev(m + 1), cur(m + 1);
    for (std::size_t j = 0; j <= m; ++j) prev[j] = 2 * j;
    for (std::size_t i = 1; i <= n; ++i) {
        cur[0] = 2 * i;
        for (std::size_t j = 1; j <= m; ++j) {
            std::size_t sub = 2;
            if (a[i - 1] == b[j - 1]) sub = 0;
            else if (std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                     std::tolower(static_cast<unsigned char>(b[j - 1])))
                sub = 1;
            cur[j] = std::min({prev[j] + 2, cur[j - 1] + 2, prev[j - 1] + sub});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
                cur[j] = std::min(cur[j], prev2[j - 2] + 2);
            }
        }
        prev2 = prev;
        prev = cur;
    }
    return prev[m];
}

}  // namespace

std::string nearest(std::string_view name, const std::vector<std::string>& candidates) {
    std::string best;
    std::size_t best_d = static_cast<std::size_t>(-1);
    for (const std::string& c : candidates) {
        if (c == name) continue;
        const std::size_t d = distance(name, c);
        if (d < best_d) {
            best_d = d;
            best = c;
        }
    }
    // Plausible: at most a third of the longer name changed (in half-units:
    // two thirds), and never more than 3 whole edits.
    const std::size_t len = std::max(name.size(), best.size());
    if (best.empty() || best_d > std::min<std::size_t>(6, (2 * len + 2) / 3)) return {};
    return best;
}

std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates) {
    const std::string n = nearest(name, candidates);
    return n.empty() ? std::string() : "; did you mean '" + n + "'?";
}

}  // namespace hsfanim::check
