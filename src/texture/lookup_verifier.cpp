// The texture-lookup verifier (lookup_verifier.hpp): interval bounds of every result a GPU of the
// given precision may return, built step by step beside the reference sampler's steps.
#include "baryviz/texture/lookup_verifier.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "baryviz/util/error.hpp"
#include "sampler_detail.hpp"

namespace baryviz {

namespace {

using texture_detail::border_color;
using texture_detail::wrap_index;

// A per-channel box, in double; empty until the first add.
struct Box {
    glm::dvec4 lo{std::numeric_limits<double>::infinity()};
    glm::dvec4 hi{-std::numeric_limits<double>::infinity()};
    glm::dvec4 magnitude{0.0};  // the largest |texel| per channel that went into the box
    bool empty = true;
    void saw(const glm::dvec4& texel) {
        for (int k = 0; k < 4; ++k) magnitude[k] = std::max(magnitude[k], std::fabs(texel[k]));
    }
    void add(const glm::dvec4& v) {
        for (int k = 0; k < 4; ++k) {
            lo[k] = std::min(lo[k], v[k]);
            hi[k] = std::max(hi[k], v[k]);
            if (std::isnan(v[k])) lo[k] = hi[k] = std::numeric_limits<double>::quiet_NaN();
        }
        empty = false;
    }
    void add(const Box& b) {
        if (b.empty) return;
        add(b.lo);
        add(b.hi);
        saw(b.magnitude);
    }
};

struct Interval {
    double lo, hi;
};

// CTS computeFloatingPointError: one unit of the coord_bits-th bit of x's significand.
double coordinate_error(float x, int bits) {
    const float a = std::fabs(x);
    if (!(a >= FLT_MIN)) return 0x1p-126;
    int e = 0;
    (void)std::frexp(a, &e);  // 2^(e−1) ≤ a < 2^e
    return std::ldexp(1.0, (e - 1) - bits);
}

// The spacing of floats at |x| (0 for 0): the reference's own roundings are within it.
double float_ulp(double x) {
    const double a = std::fabs(x);
    if (!(a > 0.0)) return 0.0;
    int e = 0;
    (void)std::frexp(a, &e);  // 2^(e−1) ≤ a < 2^e
    return std::ldexp(1.0, std::max(e - 24, -149));
}

std::int64_t floor_cell(double x) { return static_cast<std::int64_t>(std::floor(std::clamp(x, -0x1p31, 0x1p31))); }

void check_cells(std::int64_t first, std::int64_t last) {
    if (last - first + 1 > kMaxVerifierCells) {
        throw InputError("lookup verifier: the coordinate's error spans " + std::to_string(last - first + 1) +
                         " texels, more than " + std::to_string(kMaxVerifierCells) +
                         " (more coord_bits or subtexel_bits, or a smaller texture)");
    }
}

glm::dvec4 fetch(const SamplerState& s, const Texture& tex, int level, int layer, std::int64_t i, std::int64_t j) {
    const std::int64_t w = tex.width(level), h = tex.height(level);
    if (i < 0 || j < 0 || i >= w || j >= h) return glm::dvec4(border_color(s, tex));
    return glm::dvec4(tex.texel(level, layer, static_cast<int>(i), static_cast<int>(j)));
}

Interval widened(double lo, double hi, double by) { return {std::max(lo - by, 0.0), std::min(hi + by, 1.0)}; }

// Every result of NEAREST or LINEAR in one level for s ∈ sr, t ∈ tr.
Box level_box(const SamplerState& s, const Texture& tex, int level, int layer, Interval sr, Interval tr, bool linear,
              const LookupPrecision& p) {
    const bool one_d = tex.target() == TextureTarget::tex_1d;
    const double w = tex.width(level), h = tex.height(level);
    const double sub = std::ldexp(1.0, -p.subtexel_bits);
    // The GPU's weight quantization plus the reference's rounding of 1 − α (< 2^-24).
    const double weight = std::ldexp(1.0, -p.weight_bits) + 0x1p-23;
    // The GPU's sub-texel precision plus the reference's roundings of s · w and u − 0.5.
    const double su = sub + 2.0 * float_ulp(std::max(std::fabs(sr.lo * w), std::fabs(sr.hi * w)) + 1.0);
    const double sv = sub + 2.0 * float_ulp(std::max(std::fabs(tr.lo * h), std::fabs(tr.hi * h)) + 1.0);
    const Interval u{sr.lo * w - su, sr.hi * w + su};
    const Interval v = one_d ? Interval{0.0, 0.0} : Interval{tr.lo * h - sv, tr.hi * h + sv};
    const auto iw = static_cast<std::int64_t>(w), ih = static_cast<std::int64_t>(h);
    Box box;
    if (!linear) {
        const std::int64_t i_first = floor_cell(u.lo), i_last = floor_cell(u.hi);
        const std::int64_t j_first = one_d ? 0 : floor_cell(v.lo), j_last = one_d ? 0 : floor_cell(v.hi);
        check_cells(i_first, i_last);
        check_cells(j_first, j_last);
        for (std::int64_t j = j_first; j <= j_last; ++j) {
            for (std::int64_t i = i_first; i <= i_last; ++i) {
                const glm::dvec4 texel = fetch(s, tex, level, layer, wrap_index(s.wrap_s, i, iw), one_d ? 0 : wrap_index(s.wrap_t, j, ih));
                box.add(texel);
                box.saw(texel);
            }
        }
        return box;
    }
    const Interval a{u.lo - 0.5, u.hi - 0.5};
    const Interval b = one_d ? Interval{0.0, 0.0} : Interval{v.lo - 0.5, v.hi - 0.5};
    const std::int64_t i_first = floor_cell(a.lo), i_last = floor_cell(a.hi);
    const std::int64_t j_first = one_d ? 0 : floor_cell(b.lo), j_last = one_d ? 0 : floor_cell(b.hi);
    check_cells(i_first, i_last);
    check_cells(j_first, j_last);
    for (std::int64_t j0 = j_first; j0 <= j_last; ++j0) {
        const Interval beta = one_d ? Interval{0.0, 0.0}
                                    : widened(std::max(b.lo - static_cast<double>(j0), 0.0),
                                              std::min(b.hi - static_cast<double>(j0), 1.0), weight);
        for (std::int64_t i0 = i_first; i0 <= i_last; ++i0) {
            const Interval alpha = widened(std::max(a.lo - static_cast<double>(i0), 0.0),
                                           std::min(a.hi - static_cast<double>(i0), 1.0), weight);
            const std::int64_t x0 = wrap_index(s.wrap_s, i0, iw), x1 = wrap_index(s.wrap_s, i0 + 1, iw);
            const std::int64_t y0 = one_d ? 0 : wrap_index(s.wrap_t, j0, ih), y1 = one_d ? 0 : wrap_index(s.wrap_t, j0 + 1, ih);
            const glm::dvec4 t00 = fetch(s, tex, level, layer, x0, y0), t10 = fetch(s, tex, level, layer, x1, y0);
            const glm::dvec4 t01 = fetch(s, tex, level, layer, x0, y1), t11 = fetch(s, tex, level, layer, x1, y1);
            box.saw(t00);
            box.saw(t10);
            box.saw(t01);
            box.saw(t11);
            // Bilinear in (α, β): extremes at the corners of the box.
            for (double al : {alpha.lo, alpha.hi}) {
                for (double be : {beta.lo, beta.hi}) {
                    if (one_d) {
                        box.add((1.0 - al) * t00 + al * t10);
                    } else {
                        box.add((1.0 - al) * (1.0 - be) * t00 + al * (1.0 - be) * t10 + (1.0 - al) * be * t01 + al * be * t11);
                    }
                }
            }
        }
    }
    return box;
}

// Every result over the LOD range for one image (layer or face) and coordinate box.
Box image_box(const SamplerState& s, const Texture& tex, int layer, Interval sr, Interval tr, Interval lambda,
              const LookupPrecision& p) {
    const int base = s.base_level;
    const double weight = std::ldexp(1.0, -p.weight_bits) + 0x1p-23;  // plus the reference's 1 − f
    Box box;
    if (lambda.lo <= 0.0) box.add(level_box(s, tex, base, layer, sr, tr, s.mag_filter == TextureFilter::linear, p));
    if (!(lambda.hi > 0.0)) return box;
    const TextureFilter f = s.min_filter;
    const double lo = std::max(lambda.lo, 0.0), hi = std::min(lambda.hi, 1024.0);
    if (f == TextureFilter::nearest || f == TextureFilter::linear) {
        box.add(level_box(s, tex, base, layer, sr, tr, f == TextureFilter::linear, p));
        return box;
    }
    int largest = std::max(tex.width(base), tex.height(base)), top = base;
    while (largest > 1) {
        largest >>= 1;
        ++top;
    }
    const int q = std::min({top, s.max_level, tex.levels() - 1});
    const bool linear = f == TextureFilter::linear_mipmap_nearest || f == TextureFilter::linear_mipmap_linear;
    if (f == TextureFilter::nearest_mipmap_nearest || f == TextureFilter::linear_mipmap_nearest) {
        auto level_of = [&](double l) {
            const double d = l <= 0.5 ? base : base + std::ceil(l + 0.5) - 1.0;
            return static_cast<int>(std::min(d, static_cast<double>(q)));
        };
        for (int d = level_of(lo); d <= level_of(hi); ++d) box.add(level_box(s, tex, d, layer, sr, tr, linear, p));
        return box;
    }
    if (base + hi >= q) box.add(level_box(s, tex, q, layer, sr, tr, linear, p));
    for (int k = static_cast<int>(std::floor(lo)); base + k < q && k <= hi; ++k) {
        const Interval frac = widened(std::max(lo - k, 0.0), std::min(hi - k, 1.0), weight);
        const Box a = level_box(s, tex, base + k, layer, sr, tr, linear, p);
        const Box b = level_box(s, tex, std::min(base + k + 1, q), layer, sr, tr, linear, p);
        for (double fr : {frac.lo, frac.hi}) {
            box.add((1.0 - fr) * a.lo + fr * b.lo);
            box.add((1.0 - fr) * a.hi + fr * b.hi);
        }
        box.saw(a.magnitude);
        box.saw(b.magnitude);
    }
    return box;
}

Interval around(float x, int bits) {
    const double e = coordinate_error(x, bits);
    return {static_cast<double>(x) - e, static_cast<double>(x) + e};
}

// The (s, t) box of a cube face for the direction box r ± e (the quotient's extremes at corners).
void face_box(int face, const glm::dvec3& r, const glm::dvec3& e, Interval& sr, Interval& tr) {
    // (s_c, t_c, m_a) as (sign, axis) picks of Table 8.19.
    struct Pick {
        double sign;
        int axis;
    };
    static const Pick table[6][3] = {
        {{-1, 2}, {-1, 1}, {1, 0}}, {{1, 2}, {-1, 1}, {-1, 0}}, {{1, 0}, {1, 2}, {1, 1}},
        {{1, 0}, {-1, 2}, {-1, 1}}, {{1, 0}, {-1, 1}, {1, 2}},  {{-1, 0}, {-1, 1}, {-1, 2}},
    };
    const Pick* pk = table[face];
    const double ma_centre = pk[2].sign * r[pk[2].axis];
    const double ma_lo = ma_centre - e[pk[2].axis], ma_hi = ma_centre + e[pk[2].axis];
    if (!(ma_lo > 0.0)) throw InputError("lookup verifier: a cube-map direction within its error of zero");
    for (int c = 0; c < 2; ++c) {
        const double centre = pk[c].sign * r[pk[c].axis], err = e[pk[c].axis];
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (double num : {centre - err, centre + err}) {
            for (double den : {ma_lo, ma_hi}) {
                // Plus the reference's roundings of the quotient and of + 1 (< 2^-23 in all).
                const double q = (num / den + 1.0) * 0.5;
                lo = std::min(lo, q - 0x1p-23);
                hi = std::max(hi, q + 0x1p-23);
            }
        }
        (c == 0 ? sr : tr) = Interval{lo, hi};
    }
}

}  // namespace

bool LookupBounds::contains(const glm::vec4& r) const {
    for (int k = 0; k < 4; ++k) {
        if (!(r[k] >= lo[k] && r[k] <= hi[k])) return false;  // NaN never
    }
    return true;
}

LookupBounds lookup_bounds(const SamplerState& sampler, const Texture& tex, const glm::vec3& coord, float lambda_base,
                           float bias_shader, const LookupPrecision& p) {
    // The wraps the reference applies (CubeWrap, sampler.hpp step 1): a GPU that clamps cube
    // faces is verified against clamped faces.
    const SamplerState s = effective_sampler(sampler, tex);
    validate_sampler(s, tex);
    if (p.coord_bits < 0 || p.coord_bits > 23 || p.subtexel_bits < 0 || p.subtexel_bits > 30 || p.weight_bits < 0 ||
        p.weight_bits > 30) {
        throw InputError("lookup verifier: coord_bits must be in 0..23, subtexel_bits and weight_bits in 0..30");
    }
    if (!(p.lod_error >= 0.0f)) throw InputError("lookup verifier: lod_error must be a number at least 0");
    for (int k = 0; k < 3; ++k) {
        if (!std::isfinite(coord[k])) throw InputError("lookup verifier: the coordinate is not finite");
    }
    // Step 3 on both ends of the LOD range (its clamps are monotone); λ' in float exactly as the
    // reference forms it, then ± lod_error in double.
    const float bias = std::clamp(s.lod_bias + bias_shader, -kMaxTextureLodBias, kMaxTextureLodBias);
    const double lambda_prime = static_cast<double>(lambda_base + bias);
    auto clamp_lod = [&](double l) {
        if (!(l >= s.min_lod)) l = s.min_lod;
        return std::min(l, static_cast<double>(s.max_lod));
    };
    Interval lambda{clamp_lod(lambda_prime - p.lod_error), clamp_lod(lambda_prime + p.lod_error)};
    if (std::isnan(lambda_base)) lambda = {static_cast<double>(s.min_lod), static_cast<double>(s.min_lod)};

    Box box;
    switch (tex.target()) {
        case TextureTarget::tex_1d:
            box = image_box(s, tex, 0, around(coord.x, p.coord_bits), {0.0, 0.0}, lambda, p);
            break;
        case TextureTarget::tex_2d:
            box = image_box(s, tex, 0, around(coord.x, p.coord_bits), around(coord.y, p.coord_bits), lambda, p);
            break;
        case TextureTarget::tex_2d_array: {
            const Interval r = around(coord.z, p.coord_bits);
            const auto first = static_cast<int>(std::clamp(std::floor(r.lo + 0.5), 0.0, static_cast<double>(tex.layers() - 1)));
            const auto last = static_cast<int>(std::clamp(std::floor(r.hi + 0.5), 0.0, static_cast<double>(tex.layers() - 1)));
            for (int layer = first; layer <= last; ++layer) {
                box.add(image_box(s, tex, layer, around(coord.x, p.coord_bits), around(coord.y, p.coord_bits), lambda, p));
            }
            break;
        }
        case TextureTarget::cube_map: {
            const glm::dvec3 r(coord);
            const glm::dvec3 e(coordinate_error(coord.x, p.coord_bits), coordinate_error(coord.y, p.coord_bits),
                               coordinate_error(coord.z, p.coord_bits));
            double major = 0.0;
            for (int k = 0; k < 3; ++k) major = std::max(major, std::fabs(r[k]) - e[k]);
            for (int k = 0; k < 3; ++k) {
                if (std::fabs(r[k]) + e[k] < major) continue;  // this axis can never be the major one
                for (int sign = 0; sign < 2; ++sign) {
                    const double lo = r[k] - e[k], hi = r[k] + e[k];
                    if ((sign == 0 && hi < 0.0) || (sign == 1 && lo >= 0.0)) continue;  // this sign impossible
                    Interval sr{}, tr{};
                    face_box(2 * k + sign, r, e, sr, tr);
                    box.add(image_box(s, tex, 2 * k + sign, sr, tr, lambda, p));
                }
            }
            break;
        }
    }
    // The roundings of float sums (8 ulps at the largest texel magnitude) and the caller's threshold.
    LookupBounds out;
    for (int k = 0; k < 4; ++k) {
        const double slack = 8.0 * float_ulp(box.magnitude[k]) + static_cast<double>(p.color_threshold[k]);
        const double lo = box.lo[k] - slack, hi = box.hi[k] + slack;
        float flo = static_cast<float>(lo), fhi = static_cast<float>(hi);
        if (static_cast<double>(flo) > lo) flo = std::nextafter(flo, -std::numeric_limits<float>::infinity());
        if (static_cast<double>(fhi) < hi) fhi = std::nextafter(fhi, std::numeric_limits<float>::infinity());
        out.lo[k] = flo;
        out.hi[k] = fhi;
    }
    return out;
}

bool is_lookup_result_valid(const SamplerState& s, const Texture& tex, const glm::vec3& coord, float lambda_base,
                            float bias_shader, const LookupPrecision& p, const glm::vec4& result) {
    return lookup_bounds(s, tex, coord, lambda_base, bias_shader, p).contains(result);
}

}  // namespace baryviz
