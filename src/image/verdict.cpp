// The outlier-budget verdict (verdict.hpp).
#include "baryviz/image/verdict.hpp"

#include <cmath>

namespace baryviz {

std::uint64_t allowed_outliers(const Tolerance& tolerance, int width, int height) {
    const double allowed = std::floor(tolerance.outliers_per_100px * (static_cast<double>(width) + height) / 100.0);
    return allowed > 0.0 ? static_cast<std::uint64_t>(allowed) : 0;
}

Verdict judge(const ImageRGBA8& reference, const ImageRGBA8& image, const Tolerance& tolerance) {
    CompareOptions options;
    options.threshold = tolerance.threshold;
    options.position_tolerance = tolerance.position_tolerance;
    Verdict v;
    v.comparison = compare_images(reference, image, options);
    v.allowed = allowed_outliers(tolerance, reference.width, reference.height);
    return v;
}

}  // namespace baryviz
