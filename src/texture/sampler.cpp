// The reference sampler (sampler.hpp): every step in the order the header writes it.
#include "baryviz/texture/sampler.hpp"

#include "sampler_detail.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>

#include "baryviz/util/error.hpp"
#include "baryviz/util/repro_math.hpp"

namespace baryviz {

namespace texture_detail {

// Table 8.20 on an integer index; the result may be −1 or n only for clamp_to_border.
std::int64_t wrap_index(TextureWrap wrap, std::int64_t i, std::int64_t n) {
    switch (wrap) {
        case TextureWrap::clamp_to_edge: return std::clamp<std::int64_t>(i, 0, n - 1);
        case TextureWrap::clamp_to_border: return std::clamp<std::int64_t>(i, -1, n);
        case TextureWrap::repeat: {
            const std::int64_t r = i % n;
            return r < 0 ? r + n : r;
        }
        case TextureWrap::mirrored_repeat: {
            std::int64_t r = i % (2 * n);
            if (r < 0) r += 2 * n;
            const std::int64_t a = r - n;
            const std::int64_t mirror = a >= 0 ? a : -(1 + a);
            return (n - 1) - mirror;
        }
    }
    return 0;
}

glm::vec4 border_color(const SamplerState& s, const Texture& tex) {
    const glm::vec4 b = s.border_color;
    switch (tex.format()) {
        case TextureFormat::rgba8:
        case TextureFormat::srgb8_alpha8: {
            glm::vec4 c;
            for (int k = 0; k < 4; ++k) c[k] = b[k] > 0.0f ? (b[k] < 1.0f ? b[k] : 1.0f) : 0.0f;  // NaN -> 0
            return c;
        }
        case TextureFormat::r32f: return {b.x, 0.0f, 0.0f, 1.0f};
        case TextureFormat::rgba32f:
        case TextureFormat::rgba16f: return b;
    }
    return b;
}

}  // namespace texture_detail

namespace {

using texture_detail::border_color;
using texture_detail::wrap_index;

bool is_mipmap_filter(TextureFilter f) { return f != TextureFilter::nearest && f != TextureFilter::linear; }

// ⌊x⌋ as an integer, x clamped to ±2^31 first, NaN -> 0 (the header's Limits).
std::int64_t floor_index(float x) {
    if (!(x == x)) return 0;
    const float f = std::floor(std::clamp(x, -0x1p31f, 0x1p31f));
    return static_cast<std::int64_t>(f);
}

// The image a coordinate reads: its layer (or cube face) and its (s, t).
struct ImageCoord {
    int layer;
    float s, t;
};

ImageCoord image_coord(const Texture& tex, const glm::vec3& p) {
    switch (tex.target()) {
        case TextureTarget::tex_1d: return {0, p.x, 0.0f};
        case TextureTarget::tex_2d: return {0, p.x, p.y};
        case TextureTarget::tex_2d_array: {
            const float l = std::floor(p.z + 0.5f);
            const float top = static_cast<float>(tex.layers() - 1);
            const int layer = !(l > 0.0f) ? 0 : (l >= top ? tex.layers() - 1 : static_cast<int>(l));  // NaN -> 0
            return {layer, p.x, p.y};
        }
        case TextureTarget::cube_map: {
            const CubeFaceCoord c = cube_face_coord(p);
            return {c.face, c.s, c.t};
        }
    }
    return {0, p.x, p.y};
}

// One texel of level d after the wrap, or the border colour.
glm::vec4 wrapped_texel(const SamplerState& s, const Texture& tex, int level, int layer, std::int64_t i, std::int64_t j,
                        std::int64_t w, std::int64_t h) {
    if (i < 0 || j < 0 || i >= w || j >= h) return border_color(s, tex);
    return tex.texel(level, layer, static_cast<int>(i), static_cast<int>(j));
}

// Step 5: NEAREST or LINEAR in one level.
glm::vec4 sample_level(const SamplerState& s, const Texture& tex, const ImageCoord& c, int level, bool linear) {
    const std::int64_t w = tex.width(level), h = tex.height(level);
    const bool one_d = tex.target() == TextureTarget::tex_1d;
    const float u = c.s * static_cast<float>(w);
    const float v = one_d ? 0.0f : c.t * static_cast<float>(h);
    if (!linear) {
        const std::int64_t i = wrap_index(s.wrap_s, floor_index(u), w);
        const std::int64_t j = one_d ? 0 : wrap_index(s.wrap_t, floor_index(v), h);
        return wrapped_texel(s, tex, level, c.layer, i, j, w, h);
    }
    const float u1 = u - 0.5f;
    const std::int64_t iu = floor_index(u1);
    float a = u1 - std::floor(u1);  // exact; NaN or inf coordinates -> 0
    if (!std::isfinite(a)) a = 0.0f;
    const std::int64_t i0 = wrap_index(s.wrap_s, iu, w), i1 = wrap_index(s.wrap_s, iu + 1, w);
    if (one_d) {
        const glm::vec4 t0 = wrapped_texel(s, tex, level, c.layer, i0, 0, w, h);
        const glm::vec4 t1 = wrapped_texel(s, tex, level, c.layer, i1, 0, w, h);
        return (1.0f - a) * t0 + a * t1;
    }
    const float v1 = v - 0.5f;
    const std::int64_t jv = floor_index(v1);
    float b = v1 - std::floor(v1);
    if (!std::isfinite(b)) b = 0.0f;
    const std::int64_t j0 = wrap_index(s.wrap_t, jv, h), j1 = wrap_index(s.wrap_t, jv + 1, h);
    const float w00 = (1.0f - a) * (1.0f - b), w10 = a * (1.0f - b), w01 = (1.0f - a) * b, w11 = a * b;
    const glm::vec4 t00 = wrapped_texel(s, tex, level, c.layer, i0, j0, w, h);
    const glm::vec4 t10 = wrapped_texel(s, tex, level, c.layer, i1, j0, w, h);
    const glm::vec4 t01 = wrapped_texel(s, tex, level, c.layer, i0, j1, w, h);
    const glm::vec4 t11 = wrapped_texel(s, tex, level, c.layer, i1, j1, w, h);
    glm::vec4 r;
    for (int k = 0; k < 4; ++k) {
        float acc = w00 * t00[k];
        acc = acc + w10 * t10[k];
        acc = acc + w01 * t01[k];
        acc = acc + w11 * t11[k];
        r[k] = acc;
    }
    return r;
}

int log2_floor(int n) {
    int e = 0;
    while (n > 1) {
        n >>= 1;
        ++e;
    }
    return e;
}

}  // namespace

void validate_sampler(const SamplerState& s, const Texture& tex) {
    if (is_mipmap_filter(s.mag_filter)) {
        throw InputError("sampler: the magnification filter must be nearest or linear (GL 4.6 §8.14.2), not a mipmap filter");
    }
    if (s.base_level < 0 || s.base_level >= tex.levels()) {
        throw InputError("sampler: base_level " + std::to_string(s.base_level) + " outside the texture's " +
                         std::to_string(tex.levels()) + " levels");
    }
    if (s.max_level < s.base_level) {
        throw InputError("sampler: max_level " + std::to_string(s.max_level) + " below base_level " +
                         std::to_string(s.base_level));
    }
    if (std::isnan(s.min_lod) || std::isnan(s.max_lod) || std::isnan(s.lod_bias)) {
        throw InputError("sampler: min_lod, max_lod and lod_bias must not be NaN");
    }
}

float repro_log2(float rho) {
    if (std::isnan(rho)) return rho;
    if (!(rho > 0.0f)) return -std::numeric_limits<float>::infinity();
    if (std::isinf(rho)) return rho;
    int e = 0;
    const float half_m = std::frexp(rho, &e);  // rho = half_m · 2^e, half_m in [0.5, 1), exact
    const double m = 2.0 * static_cast<double>(half_m);
    return static_cast<float>(static_cast<double>(e - 1) + repro::log(m) / std::numbers::ln2);
}

CubeFaceCoord cube_face_coord(const glm::vec3& r) {
    const float ax = std::fabs(r.x), ay = std::fabs(r.y), az = std::fabs(r.z);
    int face;
    float sc, tc, ma;
    if (ax >= ay && ax >= az) {
        face = r.x >= 0.0f ? 0 : 1;
        sc = face == 0 ? -r.z : r.z;
        tc = -r.y;
        ma = ax;
    } else if (ay >= az) {
        face = r.y >= 0.0f ? 2 : 3;
        sc = r.x;
        tc = face == 2 ? r.z : -r.z;
        ma = ay;
    } else {
        face = r.z >= 0.0f ? 4 : 5;
        sc = face == 4 ? r.x : -r.x;
        tc = -r.y;
        ma = az;
    }
    return {face, (sc / ma + 1.0f) * 0.5f, (tc / ma + 1.0f) * 0.5f};
}

float lod_from_gradients(const SamplerState& s, const Texture& tex, const glm::vec3& p, const glm::vec3& dx,
                         const glm::vec3& dy) {
    validate_sampler(s, tex);
    const float wb = static_cast<float>(tex.width(s.base_level)), hb = static_cast<float>(tex.height(s.base_level));
    float dsx = dx.x, dtx = dx.y, dsy = dy.x, dty = dy.y;
    switch (tex.target()) {
        case TextureTarget::tex_1d: dtx = dty = 0.0f; break;
        case TextureTarget::tex_2d:
        case TextureTarget::tex_2d_array: break;
        case TextureTarget::cube_map: {
            // (s_c, t_c, |m_a|) and their derivatives as signed picks of the components.
            const CubeFaceCoord c = cube_face_coord(p);
            auto face_derivative = [&](const glm::vec3& d, float& ds, float& dt) {
                float sc, tc, ama, dsc, dtc, dma;
                switch (c.face) {
                    case 0: sc = -p.z, tc = -p.y, ama = p.x, dsc = -d.z, dtc = -d.y, dma = d.x; break;
                    case 1: sc = p.z, tc = -p.y, ama = -p.x, dsc = d.z, dtc = -d.y, dma = -d.x; break;
                    case 2: sc = p.x, tc = p.z, ama = p.y, dsc = d.x, dtc = d.z, dma = d.y; break;
                    case 3: sc = p.x, tc = -p.z, ama = -p.y, dsc = d.x, dtc = -d.z, dma = -d.y; break;
                    case 4: sc = p.x, tc = -p.y, ama = p.z, dsc = d.x, dtc = -d.y, dma = d.z; break;
                    default: sc = -p.x, tc = -p.y, ama = -p.z, dsc = -d.x, dtc = -d.y, dma = -d.z; break;
                }
                const float ma2 = ama * ama;
                ds = ((dsc * ama - sc * dma) / ma2) * 0.5f;
                dt = ((dtc * ama - tc * dma) / ma2) * 0.5f;
            };
            face_derivative(dx, dsx, dtx);
            face_derivative(dy, dsy, dty);
            break;
        }
    }
    const float dux = dsx * wb, dvx = dtx * hb, duy = dsy * wb, dvy = dty * hb;
    const float rho_x = std::sqrt(dux * dux + dvx * dvx);
    const float rho_y = std::sqrt(duy * duy + dvy * dvy);
    // max(ρ_x, ρ_y); a NaN in either stays NaN (step 3 then takes min_lod).
    const float rho = (std::isnan(rho_x) || std::isnan(rho_y)) ? std::numeric_limits<float>::quiet_NaN()
                                                              : std::max(rho_x, rho_y);
    return repro_log2(rho);
}

SamplerState effective_sampler(const SamplerState& sampler, const Texture& tex) {
    SamplerState s = sampler;
    if (tex.target() == TextureTarget::cube_map && s.cube_wrap == CubeWrap::clamp_to_edge) {
        s.wrap_s = s.wrap_t = TextureWrap::clamp_to_edge;
    }
    return s;
}

glm::vec4 sample_with_lod(const SamplerState& sampler, const Texture& tex, const glm::vec3& p, float lambda_base,
                          float bias_shader) {
    // CubeWrap::clamp_to_edge (sampler.hpp, step 1): a cube map's wraps as that choice applies them.
    const SamplerState s = effective_sampler(sampler, tex);
    validate_sampler(s, tex);
    // Step 3.
    const float bias = std::clamp(s.lod_bias + bias_shader, -kMaxTextureLodBias, kMaxTextureLodBias);
    const float lambda_prime = lambda_base + bias;
    float lambda = lambda_prime;
    if (!(lambda >= s.min_lod)) lambda = s.min_lod;  // NaN too
    if (lambda > s.max_lod) lambda = s.max_lod;
    // Step 4.
    const ImageCoord c = image_coord(tex, p);
    const int base = s.base_level;
    if (!(lambda > 0.0f)) return sample_level(s, tex, c, base, s.mag_filter == TextureFilter::linear);
    const TextureFilter f = s.min_filter;
    if (!is_mipmap_filter(f)) return sample_level(s, tex, c, base, f == TextureFilter::linear);
    const int p_top = base + log2_floor(std::max(tex.width(base), tex.height(base)));
    const int q = std::min({p_top, s.max_level, tex.levels() - 1});
    const bool linear_in_level = f == TextureFilter::linear_mipmap_nearest || f == TextureFilter::linear_mipmap_linear;
    const float lam = std::min(lambda, 1024.0f);  // beyond any chain: keeps the int conversions defined
    if (f == TextureFilter::nearest_mipmap_nearest || f == TextureFilter::linear_mipmap_nearest) {
        int d = base;
        if (lam > 0.5f) d = base + static_cast<int>(std::ceil(lam + 0.5f)) - 1;
        return sample_level(s, tex, c, std::min(d, q), linear_in_level);
    }
    if (static_cast<float>(base) + lam >= static_cast<float>(q)) return sample_level(s, tex, c, q, linear_in_level);
    const float fl = std::floor(lam);
    const int d1 = base + static_cast<int>(fl);
    const int d2 = std::min(d1 + 1, q);
    const float frac = lam - fl;
    const glm::vec4 t1 = sample_level(s, tex, c, d1, linear_in_level);
    const glm::vec4 t2 = sample_level(s, tex, c, d2, linear_in_level);
    glm::vec4 r;
    for (int k = 0; k < 4; ++k) r[k] = (1.0f - frac) * t1[k] + frac * t2[k];
    return r;
}

glm::vec4 texture(const SamplerState& s, const Texture& tex, const glm::vec3& coord, float bias) {
    return sample_with_lod(s, tex, coord, 0.0f, bias);
}

glm::vec4 textureLod(const SamplerState& s, const Texture& tex, const glm::vec3& coord, float lod) {
    return sample_with_lod(s, tex, coord, lod, 0.0f);
}

glm::vec4 textureGrad(const SamplerState& s, const Texture& tex, const glm::vec3& coord, const glm::vec3& dPdx,
                      const glm::vec3& dPdy) {
    return sample_with_lod(s, tex, coord, lod_from_gradients(s, tex, coord, dPdx, dPdy), 0.0f);
}

glm::vec4 texelFetch(const Texture& tex, const glm::ivec3& t, int level) {
    switch (tex.target()) {
        case TextureTarget::tex_1d: return tex.texel_or_zero(level, 0, t.x, 0);
        case TextureTarget::tex_2d: return tex.texel_or_zero(level, 0, t.x, t.y);
        case TextureTarget::tex_2d_array:
        case TextureTarget::cube_map: return tex.texel_or_zero(level, t.z, t.x, t.y);
    }
    return glm::vec4(0.0f);
}

glm::ivec3 textureSize(const Texture& tex, int level) {
    if (level < 0 || level >= tex.levels()) return glm::ivec3(0);
    switch (tex.target()) {
        case TextureTarget::tex_1d: return {tex.width(level), 0, 0};
        case TextureTarget::tex_2d:
        case TextureTarget::cube_map: return {tex.width(level), tex.height(level), 0};
        case TextureTarget::tex_2d_array: return {tex.width(level), tex.height(level), tex.layers()};
    }
    return glm::ivec3(0);
}

}  // namespace baryviz
