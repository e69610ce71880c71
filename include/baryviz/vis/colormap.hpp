#pragma once
// Named colour maps (`--colormap NAME`): a data value and a display range in, a colour out.
//
//   thesis    The ramp of the thesis, listing 5 (sections 3.3-3.5): red -> green over [lo, 0],
//             green -> blue over [0, hi]; 0 is always pure green.
//   viridis   matplotlib's default map (van der Walt, Smith & Firing, 2015), perceptually
//             uniform and sequential. Table: matplotlib `_viridis_data`, 256 entries, CC0.
//   turbo     Google's improved rainbow (Anton Mikhailov, 2019). Table: `turbo_srgb_floats`,
//             256 entries, Copyright 2019 Google LLC, Apache-2.0.
//   coolwarm  Moreland's diverging blue -> grey -> red ("Diverging Color Maps for Scientific
//             Visualization", ISVC 2009), meant for signed data such as curvature. Table: his
//             published CoolWarmFloat33.csv, 33 entries, from (59,76,192) via (221,221,221)
//             to (180,4,38).
// Each published table's source and licence is cited in full in its own file,
// src/vis/colormap_<name>.cpp; the thesis ramp's three entries are in src/vis/colormap.cpp.
//
// Colour encoding. Every colour here is an RGB triple of floats in [0, 1] holding sRGB-encoded
// DISPLAY values, exactly as the tables are published (they were designed as sRGB screen
// colours). They are not linear light: the renderer writes them straight into its RGBA8 target
// (x 255, rounded) with no transfer function, so a table entry appears on screen as published.
// Interpolation between entries is likewise done on these encoded values, as matplotlib does.
// Anything that wants to do lighting on a map colour in linear light must decode it first.
//
// Lookup (the per-fragment path). A map is a table of n >= 2 entries placed at t = i/(n-1);
// for t in [0,1], x = t*(n-1), i = floor(x) (capped at n-2), f = x - i, and the colour is
// (1-f)*entry[i] + f*entry[i+1] per channel, in float; so t = i/(n-1) gives entry i exactly.
// t is clamped to [0, 1]; NaN gives `no_data_color` (magenta, below). Only +, -, *, /,
// comparisons and float->int conversion are used, no libm function, so the result is
// bit-identical on every IEEE-754 machine built without -ffast-math and without FMA
// contraction (the project's flags).
//
// From value to t. `map(value, range)` first clamps the value to [lo, hi] (NaN stays NaN and
// gives the no-data colour; +-inf clamp to the ends), then normalises it:
//   Linear       (viridis, turbo, coolwarm)  t = (v - lo) / (hi - lo).
//   ZeroCentered  (thesis)  t = 0.5 - 0.5 * (v / lo) for v < 0,  t = 0.5 + 0.5 * (v / hi) for
//                v > 0,  t = 0.5 for v = 0; so lo -> 0, 0 -> 0.5, hi -> 1, each side linear.
//                After clamping, v < 0 implies lo <= v < 0 (and v > 0 implies hi > 0), so no
//                division by zero can occur. A range that does not straddle 0 simply uses one
//                half of the map: [2, 5] gives t in [0.7, 1] (greenish blue to blue).
// If the range is degenerate (not lo < hi, which value_range.hpp never produces), Linear maps
// every non-NaN value to t = 0.5, and ZeroCentered proceeds as above (still well defined).
//
// The thesis ramp: what is kept of listing 5 and why.
//   * Kept: three anchors, red (1,0,0) at the minimum, green (0,1,0) at 0, blue (0,0,1) at the
//     maximum, linear in RGB on each side with val/min_gc and val/max_gc as the parameters —
//     the listing's interpolation(), and its comments ("negative numbers until 0 -> map from red
//     to green", "from green to blue, from 0 to positive"). So it is a 3-entry table
//     {red, green, blue} looked up with the ZeroCentered normalisation above.
//   * Dropped: the division of the colour by mean_negative_gc/5 (mean_positive_gc/5). Dividing a
//     colour by a data-dependent scalar is not a colour map: it leaves [0, 1] (saturating or
//     darkening the whole mesh depending on the data), flips sign for negative means, and is
//     undefined for a zero mean. It reads as a draft contrast hack; choosing the range
//     (`--range percentile:P`) is the principled way to get that contrast.
//   * Fixed: the listing's negative branch, interpolation(red, green, val/min_gc), literally
//     puts green at the minimum and red just below 0, so colours jump from red to green at 0.
//     We follow its comment (red at the minimum, green at 0), which is continuous at 0 and
//     matches section 3.4's "green for flat surfaces".
#include <array>
#include <span>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

#include "baryviz/texture/sampler.hpp"
#include "baryviz/texture/texture.hpp"
#include "baryviz/vis/value_range.hpp"

namespace baryviz::vis {

// One table entry, three floats (sRGB-encoded R, G, B in [0, 1]); a table is a contiguous
// array of them, ready to upload as an RGB32F 1D texture.
using Rgb = std::array<float, 3>;

// The colour of a missing value (NaN), and of any region a mode marks as "no data": magenta, the
// colour no map here contains. Chosen as the farthest colour in RGB from all four maps AS LIT
// (lighting.hpp multiplies a data colour by 0.6 to 1, the no-data colour too): the best of a
// 5×5×5 grid of candidates; its least distance, 0.37, is to viridis's dark purple end, and
// tests/vis/test_no_data_color.cpp checks it against every table. The grey 0.5 it replaces was
// 0.03 from coolwarm's grey middle dimmed by the lighting.
inline constexpr glm::vec3 no_data_color{1.0f, 0.0f, 1.0f};

enum class Normalization { linear, zero_centered };

// A named map. The registry's maps live for the whole program; one built by hand must not
// outlive the name, citation and table it was given (it keeps views of them).
class ColorMap {
public:
    ColorMap(std::string_view name, std::string_view citation, Normalization normalization,
             std::span<const Rgb> table)
        : name_(name), citation_(citation), normalization_(normalization), table_(table) {}
    // A map whose at() samples `texture` (colormap_table_texture of `table`; the caller keeps it
    // alive) instead of reading the table: see "The colour map as a 1D texture" below.
    ColorMap(std::string_view name, std::string_view citation, Normalization normalization,
             std::span<const Rgb> table, const Texture* texture)
        : name_(name), citation_(citation), normalization_(normalization), table_(table), texture_(texture) {}

    std::string_view name() const { return name_; }
    // One line: who designed it and where the table comes from.
    std::string_view citation() const { return citation_; }
    Normalization normalization() const { return normalization_; }
    // The raw entries, entry i at t = i/(size-1). For a GPU backend: sampling a 1D texture of
    // these with GL_LINEAR at coordinate (t*(size-1) + 0.5)/size reproduces `at(t)` up to the
    // GPU's filtering precision.
    std::span<const Rgb> table() const { return table_; }

    // The 1D texture at() samples, or null for the table lookup.
    const Texture* texture() const { return texture_; }

    // The colour at t (clamped to [0,1]); NaN -> no_data_color.
    glm::vec3 at(float t) const;
    // The t that `map` looks up for this value and range (NaN for NaN).
    float normalize(float value, ValueRange range) const;
    // at(normalize(value, range)).
    glm::vec3 map(float value, ValueRange range) const;

private:
    std::string_view name_;
    std::string_view citation_;
    Normalization normalization_;
    std::span<const Rgb> table_;
    const Texture* texture_ = nullptr;
};

// The map of that name, or its texture variant for "NAME:texture" (below). Throws
// baryviz::InputError, listing the valid names, on any other.
const ColorMap& colormap_by_name(std::string_view name);

// All names, in the order of the table at the top of this file ("thesis" first).
std::span<const std::string_view> colormap_names();

// A GLSL (version 330) function `vec3 <function_name>(float t)` that performs the same lookup
// with the table inlined as a const array (t clamped; NaN is the caller's business in GLSL,
// where it cannot be tested portably). For the OpenGL backend. For a texture variant: a
// `uniform sampler1D <function_name>_texture` (on kColormapTextureUnit) and the lookup above.
std::string glsl_colormap_function(const ColorMap& map, std::string_view function_name);

// --- The colour map as a 1D texture (`--colormap-texture`, Scene::colormap_texture) ----------
// The GL backend can hold a map's table as a 1D texture and let the texture unit interpolate;
// these functions make the reference do the same, through the reference sampler
// (texture/sampler.hpp), so that both backends can be compared on that route too.
//   The texture: TEXTURE_1D, RGBA32F, n = table size texels, one level; texel i = (entry i, 1).
//     RGBA32F and not RGBA8: the published entries are floats (viridis's 0.267004, ...) that
//     8 bits would round by up to 1/510 before any filtering, and a GPU filters RGBA8 in 8-bit
//     fixed point (README, "Textures on llvmpipe"); in float the texture route differs from the
//     table route only by the filter's arithmetic.
//   The sampler: LINEAR / LINEAR, CLAMP_TO_EDGE (GL 4.6 §8.14.2 -- one level, so λ does not matter).
//   The lookup for t (NaN -> no_data_color; t clamped to [0, 1]):
//     s = (t · (n − 1) + 0.5) / n  -- texel centre i is at s = (i + 0.5) / n, so t = i / (n − 1)
//     lands on texel i; then textureLod(sampler1D, s, 0).rgb: u = s · n, u' = u − 0.5,
//     i0 = ⌊u'⌋, α = u' − i0, τ = (1 − α) · τ_i0 + α · τ_i0+1 (§8.14.2, the sampler's order).
//   Against the table route (at() above): the same interpolation up to the roundings of s and
//   u (a few ulps of float at n); tests/vis/test_colormap_texture.cpp bounds it with the lookup
//   verifier (texture/lookup_verifier.hpp) and checks the entries.
// Which modes: every lookup goes through ColorMap::at (DataUniforms::color_of per fragment, the
// vertex stage's lookups of the colour route and curvature-constant, the colour bar), so every
// data mode uses the texture when the scene's map is a texture variant; the GLSL twin is the
// color_map_at() glsl_colormap_function emits for such a map (a sampler1D on texture unit
// kColormapTextureUnit).
//
// Limits: the variant's at() is not bit-identical to the table's (see above); a map built by
// hand with a texture must be given colormap_table_texture of its own table.

// The texture unit the GL backend binds the colour-map texture to (0: per-face data, 1: mode
// texture's image).
inline constexpr int kColormapTextureUnit = 2;
// The suffix of a texture variant's name: "viridis:texture".
inline constexpr std::string_view kColormapTextureSuffix = ":texture";

Texture colormap_table_texture(std::span<const Rgb> table);
SamplerState colormap_texture_sampler();
// s for t in [0, 1] (above), in float.
float colormap_texture_coord(float t, int n);
// The texture variant of a registry map (the same map when it is one already): name + ":texture",
// the same citation, normalization and table, at() by the texture. Built once, thread-safe.
const ColorMap& colormap_texture_variant(const ColorMap& map);

// The raw published tables (prefer colormap_by_name(...).table()).
namespace tables {
std::span<const Rgb> thesis();    // 3 entries: red, green, blue
std::span<const Rgb> viridis();   // 256 entries
std::span<const Rgb> turbo();     // 256 entries
std::span<const Rgb> coolwarm();  // 33 entries
}  // namespace tables

}  // namespace baryviz::vis
