// Colour-map lookup, the thesis ramp and the registry of named maps (see colormap.hpp).
#include "baryviz/vis/colormap.hpp"

#include <string>
#include <vector>

#include "baryviz/util/error.hpp"

namespace baryviz::vis {

namespace tables {
namespace {
// Thesis, listing 5: red at the minimum, green at 0, blue at the maximum.
constexpr Rgb k_thesis[3] = {{1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 1.0f}};
}  // namespace

std::span<const Rgb> thesis() { return k_thesis; }
}  // namespace tables

namespace {

// The texture variant's lookup of t in [0, 1] (colormap.hpp). Out of line and cold, so that the
// table lookup below compiles as it did before the variant existed: inlined here, the sampler's
// code and its static's guard made every ColorMap::map call 13 % dearer (callgrind,
// curvature-constant on bumpy-sphere:5 at 1024², 125.5M -> 142.1M Ir in ColorMap::map).
[[gnu::noinline, gnu::cold]] glm::vec3 texture_lookup(const Texture& texture, float t, int entries) {
    static const SamplerState sampler = colormap_texture_sampler();
    const glm::vec4 c = textureLod(sampler, texture, glm::vec3(colormap_texture_coord(t, entries), 0.0f, 0.0f), 0.0f);
    return {c.x, c.y, c.z};
}

}  // namespace

glm::vec3 ColorMap::at(float t) const {
    if (t != t) return no_data_color;  // NaN
    if (t < 0.0f) t = 0.0f;
    if (t > 1.0f) t = 1.0f;
    if (texture_ != nullptr) return texture_lookup(*texture_, t, static_cast<int>(table_.size()));
    const int last = static_cast<int>(table_.size()) - 1;  // >= 1
    const float x = t * static_cast<float>(last);
    int i = static_cast<int>(x);  // x >= 0: truncation is floor
    if (i > last - 1) i = last - 1;
    const float f = x - static_cast<float>(i);
    const float g = 1.0f - f;
    const Rgb& a = table_[static_cast<std::size_t>(i)];
    const Rgb& b = table_[static_cast<std::size_t>(i) + 1];
    return {g * a[0] + f * b[0], g * a[1] + f * b[1], g * a[2] + f * b[2]};
}

float ColorMap::normalize(float v, ValueRange range) const {
    if (v != v) return v;  // NaN stays NaN: the no-data colour
    const float lo = range.lo;
    const float hi = range.hi;
    if (normalization_ == Normalization::linear) {
        if (!(lo < hi)) return 0.5f;
        if (v <= lo) return 0.0f;
        if (v >= hi) return 1.0f;
        return (v - lo) / (hi - lo);
    }
    // ZeroCentered: clamp to [lo, hi] first, so that v < 0 implies lo < 0 and v > 0 implies hi > 0.
    if (v < lo) v = lo;
    if (v > hi) v = hi;
    if (v < 0.0f) return 0.5f - 0.5f * (v / lo);
    if (v > 0.0f) return 0.5f + 0.5f * (v / hi);
    return 0.5f;
}

glm::vec3 ColorMap::map(float value, ValueRange range) const { return at(normalize(value, range)); }

namespace {

constexpr std::string_view k_names[] = {"thesis", "viridis", "turbo", "coolwarm"};
constexpr std::string_view k_texture_names[] = {"thesis:texture", "viridis:texture", "turbo:texture", "coolwarm:texture"};

const ColorMap* all_maps() {
    static const ColorMap maps[] = {
        ColorMap("thesis",
                 "Thesis listing 5: red at the minimum, green at 0, blue at the maximum, linear in RGB",
                 Normalization::zero_centered, tables::thesis()),
        ColorMap("viridis", "viridis: Smith, van der Walt & Firing (2015), matplotlib table, CC0",
                 Normalization::linear, tables::viridis()),
        ColorMap("turbo", "Turbo: Mikhailov (2019), Google's turbo_srgb_floats, Apache-2.0",
                 Normalization::linear, tables::turbo()),
        ColorMap("coolwarm", "cool-warm: Moreland (2009), diverging, table CoolWarmFloat33",
                 Normalization::linear, tables::coolwarm()),
    };
    return maps;
}

// The texture variants of all_maps(), in the same order (colormap.hpp).
struct TextureMaps {
    std::vector<Texture> textures;
    std::vector<ColorMap> maps;
    TextureMaps() {
        const ColorMap* plain = all_maps();
        textures.reserve(std::size(k_names));
        maps.reserve(std::size(k_names));
        for (std::size_t i = 0; i < std::size(k_names); ++i) textures.push_back(colormap_table_texture(plain[i].table()));
        for (std::size_t i = 0; i < std::size(k_names); ++i) {
            maps.emplace_back(k_texture_names[i], plain[i].citation(), plain[i].normalization(), plain[i].table(),
                              &textures[i]);
        }
    }
};

const TextureMaps& texture_maps() {
    static const TextureMaps maps;
    return maps;
}

}  // namespace

Texture colormap_table_texture(std::span<const Rgb> table) {
    if (table.size() < 2) throw InputError("colour-map texture: a table needs at least 2 entries");
    Texture tex = Texture::make_1d(TextureFormat::rgba32f, static_cast<int>(table.size()), 1);
    std::vector<glm::vec4> texels;
    texels.reserve(table.size());
    for (const Rgb& c : table) texels.emplace_back(c[0], c[1], c[2], 1.0f);
    tex.set_image(0, 0, static_cast<int>(table.size()), 1, texels);
    return tex;
}

SamplerState colormap_texture_sampler() {
    SamplerState s;
    s.min_filter = TextureFilter::linear;
    s.mag_filter = TextureFilter::linear;
    s.wrap_s = s.wrap_t = s.wrap_r = TextureWrap::clamp_to_edge;
    return s;
}

float colormap_texture_coord(float t, int n) {
    return (t * static_cast<float>(n - 1) + 0.5f) / static_cast<float>(n);
}

const ColorMap& colormap_texture_variant(const ColorMap& map) {
    if (map.texture() != nullptr) return map;
    const ColorMap* plain = all_maps();
    for (std::size_t i = 0; i < std::size(k_names); ++i) {
        if (&plain[i] == &map || plain[i].name() == map.name()) return texture_maps().maps[i];
    }
    throw InputError("colour-map texture: \"" + std::string(map.name()) + "\" is not a registered colour map");
}

std::span<const std::string_view> colormap_names() { return k_names; }

const ColorMap& colormap_by_name(std::string_view name) {
    const ColorMap* maps = all_maps();
    for (std::size_t i = 0; i < std::size(k_names); ++i) {
        if (maps[i].name() == name) return maps[i];
        if (k_texture_names[i] == name) return texture_maps().maps[i];
    }
    std::string valid;
    for (std::string_view n : k_names) {
        if (!valid.empty()) valid += ", ";
        valid += n;
    }
    throw InputError("unknown colour map \"" + std::string(name) + "\" (valid: " + valid + ")");
}

}  // namespace baryviz::vis
