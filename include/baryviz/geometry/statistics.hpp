#pragma once
// Summaries of per-element values (what `baryviz curvature` prints, and what a colour map's range
// can be chosen from).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace baryviz {

struct Summary {
    std::size_t count = 0;  // values summarized (those the mask lets through)
    double min = 0.0, max = 0.0, mean = 0.0;
    // Percentiles 1, 5, 10, 25, 50, 75, 90, 95, 99 (linear interpolation between order
    // statistics, as numpy's default).
    static constexpr double kPercentiles[9] = {1, 5, 10, 25, 50, 75, 90, 95, 99};
    double percentile[9] = {};
};

// Over values[i] where mask is empty or mask[i] != 0. The mean is summed in index order. All zero
// when nothing passes.
Summary summarize(const std::vector<double>& values, const std::vector<std::uint8_t>& mask = {});

// The q-th percentile (0..100) of sorted values, linear interpolation; 0 for an empty vector.
double percentile_of_sorted(const std::vector<double>& sorted, double q);

}  // namespace baryviz
