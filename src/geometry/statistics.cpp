#include "baryviz/geometry/statistics.hpp"

#include <algorithm>
#include <cmath>

namespace baryviz {

double percentile_of_sorted(const std::vector<double>& sorted, double q) {
    if (sorted.empty()) return 0.0;
    const double position = q / 100.0 * static_cast<double>(sorted.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(position));
    const auto hi = std::min(lo + 1, sorted.size() - 1);
    const double t = position - static_cast<double>(lo);
    return sorted[lo] + t * (sorted[hi] - sorted[lo]);
}

Summary summarize(const std::vector<double>& values, const std::vector<std::uint8_t>& mask) {
    Summary s;
    std::vector<double> kept;
    kept.reserve(values.size());
    double sum = 0.0;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (!mask.empty() && !mask[i]) continue;
        kept.push_back(values[i]);
        sum += values[i];
    }
    s.count = kept.size();
    if (kept.empty()) return s;
    s.mean = sum / static_cast<double>(kept.size());
    std::sort(kept.begin(), kept.end());
    s.min = kept.front();
    s.max = kept.back();
    for (int i = 0; i < 9; ++i) s.percentile[i] = percentile_of_sorted(kept, Summary::kPercentiles[i]);
    return s;
}

}  // namespace baryviz
