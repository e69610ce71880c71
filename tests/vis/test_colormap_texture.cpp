// The colour map as a 1D texture (colormap.hpp, "The colour map as a 1D texture";
// colormap_texture.hpp): the RGBA32F texture holds the table, t = i/(n-1) returns entry i, the
// table's own lookup lies within the lookup verifier's bounds of the texture lookup between
// entries, and an image drawn through the texture differs from the table's by a bounded amount.
#include "mode_test_support.hpp"

#include "baryviz/image/compare.hpp"
#include "baryviz/mesh/shapes.hpp"
#include "baryviz/texture/lookup_verifier.hpp"
#include "baryviz/vis/builtin_data.hpp"
#include "baryviz/vis/colormap.hpp"
#include "baryviz/vis/colormap_texture.hpp"
#include "baryviz/vis/mesh_geometry.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <string>

using namespace baryviz;

TEST_CASE("colour-map texture: RGBA32F, one texel per entry, the entries as they are") {
    for (std::string_view name : vis::colormap_names()) {
        const vis::ColorMap& plain = vis::colormap_by_name(name);
        const vis::ColorMap& tex = vis::colormap_texture_variant(plain);
        CAPTURE(name);
        REQUIRE(tex.texture() != nullptr);
        CHECK(tex.name() == std::string(name) + ":texture");
        CHECK(&vis::colormap_by_name(std::string(name) + ":texture") == &tex);
        CHECK(&vis::colormap_texture_variant(tex) == &tex);
        const Texture& t = *tex.texture();
        CHECK(t.target() == TextureTarget::tex_1d);
        CHECK(t.format() == TextureFormat::rgba32f);
        CHECK(t.levels() == 1);
        REQUIRE(t.width(0) == static_cast<int>(plain.table().size()));
        for (int i = 0; i < t.width(0); ++i) {
            const vis::Rgb& e = plain.table()[static_cast<std::size_t>(i)];
            CHECK(t.texel(0, 0, i, 0) == glm::vec4(e[0], e[1], e[2], 1.0f));
        }
    }
}

TEST_CASE("colour-map texture: t = i/(n-1) lands on texel centre i and returns entry i") {
    for (std::string_view name : vis::colormap_names()) {
        const vis::ColorMap& plain = vis::colormap_by_name(name);
        const vis::ColorMap& tex = vis::colormap_texture_variant(plain);
        const int n = static_cast<int>(plain.table().size());
        CAPTURE(name);
        int exact = 0;
        for (int i = 0; i < n; ++i) {
            const float t = static_cast<float>(i) / static_cast<float>(n - 1);
            const vis::Rgb& e = plain.table()[static_cast<std::size_t>(i)];
            // s = (t·(n − 1) + 0.5) / n; u − 0.5 = s·n − 0.5 = i, so α = 0: (1 − 0)·entry i + 0·entry i+1.
            const bool hit = tex.at(t) == glm::vec3(e[0], e[1], e[2]);
            exact += hit ? 1 : 0;
            CHECK_MESSAGE(hit, "entry " << i);
        }
        MESSAGE(name << ": " << exact << " of " << n << " entries exact");
    }
}

TEST_CASE("colour-map texture: between entries the table's lookup is within the verifier's bounds") {
    LookupPrecision precision;  // CTS's coordinate bits (22), and 16 sub-texel and weight bits
    precision.subtexel_bits = 16;
    precision.weight_bits = 16;
    const SamplerState sampler = vis::colormap_texture_sampler();
    for (std::string_view name : vis::colormap_names()) {
        const vis::ColorMap& plain = vis::colormap_by_name(name);
        const vis::ColorMap& tex = vis::colormap_texture_variant(plain);
        const int n = static_cast<int>(plain.table().size());
        CAPTURE(name);
        int outside = 0, outside_reference = 0;
        float worst = 0.0f;
        for (int k = 0; k <= 4096; ++k) {
            // Not dyadic: t·(n − 1) + 0.5, its quotient by n and back round (k / 4096 would not).
            const float t = (static_cast<float>(k) + 0.3183099f) / 4097.3f;
            const glm::vec3 coord(vis::colormap_texture_coord(t, n), 0.0f, 0.0f);
            const LookupBounds b = lookup_bounds(sampler, *tex.texture(), coord, 0.0f, 0.0f, precision);
            const glm::vec3 analytic = plain.at(t), textured = tex.at(t);
            outside += b.contains(glm::vec4(analytic, 1.0f)) ? 0 : 1;
            outside_reference += b.contains(glm::vec4(textured, 1.0f)) ? 0 : 1;
            for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(analytic[c] - textured[c]));
        }
        CHECK(outside == 0);
        CHECK(outside_reference == 0);
        MESSAGE(name << ": largest |table - texture| over 4097 t: " << worst << ", verifier rejects the table's " << outside);
        CHECK(worst < 1.0f / 2048.0f);  // far below one 8-bit step
    }
}

TEST_CASE("colour-map texture: a map with a texture reads the texture, not its table") {
    // A texture that is not the table (all zeros): the lookup must show it.
    const vis::ColorMap& viridis = vis::colormap_by_name("viridis");
    const Texture zeros = Texture::make_1d(TextureFormat::rgba32f, static_cast<int>(viridis.table().size()), 1);
    const vis::ColorMap fake("fake", "test", vis::Normalization::linear, viridis.table(), &zeros);
    CHECK(fake.at(0.3f) == glm::vec3(0.0f));
    CHECK(viridis.at(0.3f) != glm::vec3(0.0f));
    CHECK(fake.at(std::nanf("")) == vis::no_data_color);
}

TEST_CASE("colour-map texture: GLSL samples a sampler1D -- the table's function has none") {
    const vis::ColorMap& plain = vis::colormap_by_name("turbo");
    const std::string a = vis::glsl_colormap_function(plain, "color_map_at");
    const std::string b = vis::glsl_colormap_function(vis::colormap_texture_variant(plain), "color_map_at");
    CHECK(a.find("sampler1D") == std::string::npos);
    CHECK(b.find("uniform sampler1D color_map_at_texture;") != std::string::npos);
    CHECK(b.find("(clamp(t, 0.0, 1.0) * 255.0 + 0.5) / 256.0") != std::string::npos);
    CHECK(b.find("vec3 color_map_at(float t)") != std::string::npos);
}

TEST_CASE("colour-map texture: a scene drawn through it differs from the table's by at most one 8-bit step") {
    const Mesh torus = make_shape("torus:1,0.4,32,16");
    const vis::MeshGeometry g = vis::build_mesh_geometry(torus);
    for (const char* mode_name : {"interpolate", "curvature-gouraud", "curvature-constant", "face-flat", "edge-linear"}) {
        const vis::RenderMode& mode = vis::render_mode_by_name(mode_name);
        vis::Scene s;
        s.mesh = &torus;
        s.geometry = &g;
        s.width = s.height = 128;
        s.data = vis::builtin_data(g, mode.default_data.empty() ? "gaussian" : mode.default_data);
        vis::Scene t = s;
        t.colormap_texture = true;
        const ImageRGBA8 a = vis::render_image(s, mode), b = vis::render_image(t, mode);
        const CompareResult c = compare_images(a, b);
        CAPTURE(mode_name);
        MESSAGE(std::string(mode_name) << ": max channel difference " << c.max_abs_difference[0] << "/" << c.max_abs_difference[1]
                          << "/" << c.max_abs_difference[2] << ", pixels differing " << c.differing_pixels);
        for (int k = 0; k < 3; ++k) CHECK(c.max_abs_difference[k] <= 1.0);
        CHECK(c.differing_share() < 0.05);
        // The option reached the lookup: the scene's map became the texture variant.
        vis::Scene prepared = t;
        prepared.geometry = &g;
        vis::use_colormap_texture(prepared);
        CHECK(prepared.colormap.ends_with(":texture"));
    }
}
