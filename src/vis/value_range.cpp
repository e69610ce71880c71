// Display ranges from data (see value_range.hpp).
#include "baryviz/vis/value_range.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <vector>

#include "baryviz/util/error.hpp"

namespace baryviz::vis {

namespace {

const char* const k_accepted =
    "expected min-max, symmetric, percentile:P with 0 < P <= 100, or A:B with finite A < B";

[[noreturn]] void bad_range(std::string_view text, std::string_view why) {
    std::string message = "invalid --range \"" + std::string(text) + "\"";
    if (!why.empty()) message += ": " + std::string(why);
    message += " (" + std::string(k_accepted) + ")";
    throw InputError(message);
}

// A whole-string decimal number ("-1.5", "2e-3", "+4", also "inf"/"nan", which callers reject
// as non-finite); false on anything else.
bool parse_number(std::string_view s, double& out) {
    if (!s.empty() && s.front() == '+') {
        s.remove_prefix(1);
        if (!s.empty() && s.front() == '-') return false;  // "+-1"
    }
    if (s.empty()) return false;
    const auto res = std::from_chars(s.data(), s.data() + s.size(), out);
    return res.ec == std::errc() && res.ptr == s.data() + s.size();
}

constexpr double kFloatMax = static_cast<double>(std::numeric_limits<float>::max());

// v as a float, with magnitudes beyond float range clamped to +-FLT_MAX (the plain conversion
// would be undefined behaviour there).
float to_float(double v) { return static_cast<float>(std::clamp(v, -kFloatMax, kFloatMax)); }

// Shortest text that reads back to the same value.
template <class T>
std::string number_text(T v) {
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, res.ptr);
}

// Nearest float at or below / at or above v (v finite and within float range).
float float_down(double v) {
    float f = to_float(v);
    if (static_cast<double>(f) > v && f > -std::numeric_limits<float>::max()) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
    return f;
}
float float_up(double v) {
    float f = to_float(v);
    if (static_cast<double>(f) < v && f < std::numeric_limits<float>::max()) f = std::nextafter(f, std::numeric_limits<float>::infinity());
    return f;
}

struct Scan {
    std::vector<double> finite;
    std::size_t ignored = 0;
};

template <class T>
Scan scan(std::span<const T> values) {
    Scan s;
    s.finite.reserve(values.size());
    for (T v : values) {
        if (std::isfinite(v)) {
            s.finite.push_back(static_cast<double>(v));
        } else {
            ++s.ignored;
        }
    }
    return s;
}

ComputedRange from_finite(const RangeSpec& spec, const std::vector<double>& v) {
    ComputedRange r;
    r.used = v.size();
    if (spec.mode == RangeMode::fixed) {
        r.range = spec.explicit_range;
        return r;
    }
    if (v.empty()) {
        r.fallback = true;
        r.range = spec.mode == RangeMode::min_max ? ValueRange{0.0f, 1.0f} : ValueRange{-1.0f, 1.0f};
        return r;
    }
    double lo = v[0], hi = v[0], max_abs = 0.0;
    for (double x : v) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
        max_abs = std::max(max_abs, std::fabs(x));
    }
    switch (spec.mode) {
        case RangeMode::min_max:
            if (lo == hi) {
                const double d = std::max(std::fabs(lo), 1.0);
                r.fallback = true;
                lo -= d;
                hi += d;
            }
            r.range = {float_down(lo), float_up(hi)};
            break;
        case RangeMode::symmetric: {
            double m = max_abs;
            if (m == 0.0) {
                m = 1.0;
                r.fallback = true;
            }
            const float mf = float_up(m);
            r.range = {-mf, mf};
            break;
        }
        case RangeMode::percentile: {
            std::vector<double> a(v.size());
            std::transform(v.begin(), v.end(), a.begin(), [](double x) { return std::fabs(x); });
            double q = percentile_linear(a, spec.percentile);
            if (q == 0.0) {
                q = max_abs;
                r.fallback = true;
            }
            if (q == 0.0) q = 1.0;
            float qf = to_float(q);
            if (qf == 0.0f) qf = std::numeric_limits<float>::denorm_min();  // q below float range
            if (lo >= 0.0) {
                r.range = {0.0f, qf};
            } else if (hi <= 0.0) {
                r.range = {-qf, 0.0f};
            } else {
                r.range = {-qf, qf};
            }
            break;
        }
        case RangeMode::fixed:
            break;
    }
    return r;
}

}  // namespace

RangeSpec parse_range_spec(std::string_view text) {
    RangeSpec spec;
    if (text == "min-max") {
        spec.mode = RangeMode::min_max;
        return spec;
    }
    if (text == "symmetric") {
        spec.mode = RangeMode::symmetric;
        return spec;
    }
    constexpr std::string_view prefix = "percentile:";
    if (text.substr(0, prefix.size()) == prefix) {
        double p = 0.0;
        if (!parse_number(text.substr(prefix.size()), p)) bad_range(text, "P is not a number");
        if (!(p > 0.0 && p <= 100.0)) bad_range(text, "P must be in (0, 100]");
        spec.mode = RangeMode::percentile;
        spec.percentile = p;
        return spec;
    }
    // A:B. The separator is the only ':' (numbers never contain one).
    const std::size_t colon = text.find(':');
    if (colon == std::string_view::npos || text.find(':', colon + 1) != std::string_view::npos) {
        bad_range(text, "");
    }
    double a = 0.0, b = 0.0;
    if (!parse_number(text.substr(0, colon), a) || !parse_number(text.substr(colon + 1), b)) {
        bad_range(text, "A and B must be numbers");
    }
    if (!std::isfinite(a) || !std::isfinite(b)) bad_range(text, "A and B must be finite");
    if (std::fabs(a) > kFloatMax || std::fabs(b) > kFloatMax) {
        bad_range(text, "A and B exceed single precision");
    }
    const float af = static_cast<float>(a);
    const float bf = static_cast<float>(b);
    if (!(a < b)) bad_range(text, "A must be less than B");
    if (!(af < bf)) bad_range(text, "A and B are equal in single precision");
    spec.mode = RangeMode::fixed;
    spec.explicit_range = {af, bf};
    return spec;
}

std::string to_string(const RangeSpec& spec) {
    switch (spec.mode) {
        case RangeMode::min_max: return "min-max";
        case RangeMode::symmetric: return "symmetric";
        case RangeMode::percentile: return "percentile:" + number_text(spec.percentile);
        case RangeMode::fixed:
            return number_text(spec.explicit_range.lo) + ":" + number_text(spec.explicit_range.hi);
    }
    return "min-max";
}

double percentile_linear(std::span<const double> values, double p) {
    std::vector<double> a;
    a.reserve(values.size());
    for (double v : values) {
        if (std::isfinite(v)) a.push_back(v);
    }
    if (a.empty()) return 0.0;
    std::sort(a.begin(), a.end());
    if (!(p > 0.0)) return a.front();
    if (!(p < 100.0)) return a.back();
    const double h = static_cast<double>(a.size() - 1) * p / 100.0;
    const std::size_t k = static_cast<std::size_t>(h);  // h >= 0: truncation is floor
    if (k + 1 >= a.size()) return a.back();
    const double f = h - static_cast<double>(k);
    return a[k] + f * (a[k + 1] - a[k]);
}

ComputedRange compute_range(const RangeSpec& spec, std::span<const float> values) {
    Scan s = scan(values);
    ComputedRange r = from_finite(spec, s.finite);
    r.ignored = s.ignored;
    return r;
}

ComputedRange compute_range(const RangeSpec& spec, std::span<const double> values) {
    Scan s = scan(values);
    ComputedRange r = from_finite(spec, s.finite);
    r.ignored = s.ignored;
    return r;
}

}  // namespace baryviz::vis
