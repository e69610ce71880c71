// The outlier-budget verdict (verdict.hpp).
#include "baryviz/image/verdict.hpp"

#include "baryviz/util/error.hpp"
#include "baryviz/util/number_text.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace baryviz {
namespace {

constexpr std::uint64_t kMaxCount = std::numeric_limits<std::uint64_t>::max();

// floor(x) as a count, saturating; x >= 0.
std::uint64_t floor_count(double x) {
    const double f = std::floor(x);
    return f >= 18446744073709549568.0 ? kMaxCount : static_cast<std::uint64_t>(f);
}

std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) { return a > kMaxCount - b ? kMaxCount : a + b; }

ChannelFormat format_of(const ImageRGBA8&) { return ChannelFormat::unorm8; }
ChannelFormat format_of(const ImageRGBA16&) { return ChannelFormat::unorm16; }
ChannelFormat format_of(const ImageRGBA32F&) { return ChannelFormat::float32; }

template <class Image>
Verdict judge_typed(const Image& reference, const Image& image, const Tolerance& tolerance) {
    if (const std::string problem = tolerance_problem(tolerance, format_of(image)); !problem.empty()) {
        throw InputError("tolerance: " + problem);
    }
    Verdict v;
    v.comparison = compare_images(reference, image, compare_options(tolerance));
    v.allowed = allowed_outliers(tolerance, reference.width, reference.height);
    return v;
}

}  // namespace

std::string tolerance_problem(const Tolerance& t, ChannelFormat format) {
    if (std::string problem = compare_options_problem(compare_options(t), format); !problem.empty()) return problem;
    if (!(t.max_outlier_percent >= 0.0 && t.max_outlier_percent <= 100.0)) {
        return "outlier share " + number_text(t.max_outlier_percent) + "% is not in 0..100%";
    }
    if (!(t.outliers_per_100px >= 0.0 && std::isfinite(t.outliers_per_100px))) {
        return "outliers per 100 px " + number_text(t.outliers_per_100px) + " is not a finite number >= 0";
    }
    return {};
}

std::string describe_thresholds(const Tolerance& t) {
    std::string s = "T=" + number_text(t.threshold);
    if (t.relative_threshold != 0.0) s += ", relative " + number_text(t.relative_threshold);
    if (t.ulp_threshold != 0) s += ", " + std::to_string(t.ulp_threshold) + " ULP";
    return s;
}

std::string describe_budget(const Tolerance& t) {
    std::string s;
    const auto part = [&s](const std::string& text) { s += (s.empty() ? "" : " + ") + text; };
    if (t.max_outlier_pixels != 0) part(std::to_string(t.max_outlier_pixels) + " pixels");
    if (t.max_outlier_percent != 0.0) part(number_text(t.max_outlier_percent) + "% of the area");
    if (t.outliers_per_100px != 0.0) part(number_text(t.outliers_per_100px) + " per 100 px of width + height");
    return s.empty() ? "none" : s;
}

CompareOptions compare_options(const Tolerance& tolerance) {
    CompareOptions options;
    options.threshold = tolerance.threshold;
    options.relative_threshold = tolerance.relative_threshold;
    options.ulp_threshold = tolerance.ulp_threshold;
    options.position_tolerance = tolerance.position_tolerance;
    return options;
}

std::uint64_t allowed_outliers(const Tolerance& tolerance, int width, int height) {
    const double w = width > 0 ? width : 0, h = height > 0 ? height : 0;
    std::uint64_t allowed = tolerance.max_outlier_pixels;
    if (tolerance.max_outlier_percent > 0.0) {
        allowed = saturating_add(allowed, floor_count(tolerance.max_outlier_percent * w * h / 100.0));
    }
    if (tolerance.outliers_per_100px > 0.0) {
        allowed = saturating_add(allowed, floor_count(tolerance.outliers_per_100px * (w + h) / 100.0));
    }
    return allowed;
}

Verdict judge(const ImageRGBA8& reference, const ImageRGBA8& image, const Tolerance& tolerance) {
    return judge_typed(reference, image, tolerance);
}
Verdict judge(const ImageRGBA16& reference, const ImageRGBA16& image, const Tolerance& tolerance) {
    return judge_typed(reference, image, tolerance);
}
Verdict judge(const ImageRGBA32F& reference, const ImageRGBA32F& image, const Tolerance& tolerance) {
    return judge_typed(reference, image, tolerance);
}

}  // namespace baryviz
