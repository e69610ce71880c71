#pragma once
// Display ranges: which interval of data values a colour map spans (`--range`).
//
// A range is chosen by one of four rules, written on the command line as
//
//   min-max        [min v, max v] over the finite values.
//   symmetric      [-m, m] with m = max |v| over the finite values (0 sits mid-map).
//   percentile:P   clamp outliers: q = the P-th percentile of |v| (0 < P <= 100, definition
//                  below), and the range is
//                      [-q, q]  when the finite values have both signs,
//                      [ 0, q]  when every finite value is >= 0 (zeros included),
//                      [-q, 0]  when every finite value is <= 0 and at least one is < 0.
//                  Values beyond the range are clamped by the colour map (colormap.hpp), so a
//                  few extreme curvatures no longer wash out the rest. percentile:100 is the
//                  maximum of |v|, i.e. `symmetric` for signed data.
//   A:B            exactly [A, B]; A and B finite decimal numbers with A < B (also after
//                  rounding to float), e.g. "-0.5:2", "1e-3:0.1".
//
// Percentile definition (deterministic, the "linear" method of numpy.percentile, Hyndman & Fan
// type 7): sort the n finite |v| ascending as a[0] <= ... <= a[n-1], let h = (n-1) * P / 100,
// k = floor(h); then q = a[k] + (h - k) * (a[k+1] - a[k])  (q = a[n-1] when k = n-1). The
// arithmetic is in double precision; the sort is a total order on finite doubles, so the
// answer does not depend on the input order.
//
// Data quirks, all without a NaN ever reaching the range:
//   * Non-finite values (NaN, +-inf) are ignored for every rule and counted (`ignored`).
//   * No finite value at all: min-max gives [0, 1], symmetric and percentile give [-1, 1];
//     `fallback` is set.
//   * Zero width: min-max on constant data c gives [c - d, c + d] with d = max(|c|, 1)
//     (c sits mid-map); symmetric with m = 0 uses m = 1; percentile with q = 0 (more than P%
//     of the values are 0) uses q = max |v| instead, and q = 1 if that is 0 too. Each sets
//     `fallback`.
//   * The computed bounds are rounded to float outwards (min-max, symmetric), so every finite
//     value that is itself a float lies inside the range; double data beyond float range give
//     bounds clamped to +-FLT_MAX.
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace baryviz::vis {

// A display range [lo, hi]. Ranges made by this header always have finite lo < hi; the colour
// maps still cope with lo >= hi (see colormap.hpp).
struct ValueRange {
    float lo = 0.0f;
    float hi = 1.0f;
    friend bool operator==(const ValueRange&, const ValueRange&) = default;
};

enum class RangeMode { min_max, symmetric, percentile, fixed };

// A parsed `--range` argument.
struct RangeSpec {
    RangeMode mode = RangeMode::min_max;
    double percentile = 100.0;  // Percentile only: P in (0, 100]
    ValueRange explicit_range;  // Explicit only: [A, B]
    friend bool operator==(const RangeSpec&, const RangeSpec&) = default;
};

// Parses "min-max", "symmetric", "percentile:P" or "A:B" (no surrounding spaces). Throws
// baryviz::InputError naming the text and the accepted forms on anything else, e.g.
// "percentile:150", "percentile:0", "3:1", "1:1", "1:inf", "abc", "".
RangeSpec parse_range_spec(std::string_view text);

// The text form that parse_range_spec reads back to an equal spec ("percentile:98", "-1:2").
std::string to_string(const RangeSpec& spec);

// A range computed from data, with what went into it.
struct ComputedRange {
    ValueRange range;
    std::size_t used = 0;     // finite values looked at
    std::size_t ignored = 0;  // NaN and infinite values skipped
    bool fallback = false;    // a rule for empty data or a zero width was applied (see above)
};

// Applies `spec` to the values. Explicit specs ignore the data but still count it.
ComputedRange compute_range(const RangeSpec& spec, std::span<const float> values);
ComputedRange compute_range(const RangeSpec& spec, std::span<const double> values);

// The P-th percentile (0 <= P <= 100) of the finite values, by the definition above; NaN and
// infinities are skipped. Returns 0 when there is no finite value. (Exposed for tests and the
// colour bar; compute_range applies it to |v|.)
double percentile_linear(std::span<const double> values, double p);

}  // namespace baryviz::vis
